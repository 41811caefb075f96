<robot name="broken">
  <link name="chassis">
</robot>

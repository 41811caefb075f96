
# --set
field.length_m=160
tractor.run_length_m=150
tractor.speed_m_s=3
field.target=row

name: wrong
sensor:
  mirror_rpm: fast

# a key given no value
name: no_value
tractor.speed_m_s:

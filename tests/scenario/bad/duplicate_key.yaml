# the same key twice in one mapping
name: duplicate_key
tractor:
  speed_m_s: 1.0
  speed_m_s: 1.5

# a typo in a key
name: typo
tractor:
  sped_m_s: 1.0

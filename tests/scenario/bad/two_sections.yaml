# two sim sections
name: two_sections
sim:
  seed: 1
tractor:
  speed_m_s: 1.0
sim:
  type: field

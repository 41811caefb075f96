# a section given nothing
name: section_empty
sim:
tractor:
  speed_m_s: 1.0

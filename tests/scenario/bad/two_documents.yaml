# a second YAML document, which yaml-cpp would drop
name: two_documents
---
tractor.speed_m_s: 1.5

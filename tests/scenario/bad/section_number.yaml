# a section given a number
name: section_number
sim: 5

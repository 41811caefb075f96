# a section given a list
name: section_list
tractor: [1, 2]

# a name that would put the output folder elsewhere
name: ../escape

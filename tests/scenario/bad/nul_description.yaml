# a description holding a NUL character
name: nul_description
description: "before\0after"

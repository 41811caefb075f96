# a name that is not UTF-8 (a raw 0xff byte)
name: "badÿname"

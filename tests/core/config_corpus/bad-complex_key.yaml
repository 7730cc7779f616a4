mint: 1
? [complex, key]
: value
"\u0000": 1

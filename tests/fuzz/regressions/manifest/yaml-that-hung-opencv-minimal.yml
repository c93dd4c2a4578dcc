%YAML:1.0
 a:g
b  -
 c

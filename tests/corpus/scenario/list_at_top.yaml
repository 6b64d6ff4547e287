# expect:  expected a YAML mapping at the top level
- 1
- 2

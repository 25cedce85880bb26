# Bad: the scene is a YAML list, not a mapping of keys to values.
- time
- machine

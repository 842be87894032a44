# expect: 2 | unknown_section.yaml:3: bridges is not a known section
# A misspelt section is refused with its line.
bridges: {model: toroidal}

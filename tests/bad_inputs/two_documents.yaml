# expect: 2 | two_documents.yaml:5: a second YAML document (after ---) is refused; allowed: one document per file.
# A file of two YAML documents: the second was dropped in silence (the session-29 audit).
base: base.yaml
---
threads: 2

# expect: 2 | wet_base.yaml:7: capillary.suction is required and missing
# A required key this scene removes (an empty value) from its base's section: named at
# the base's section with the base's file (it named this file at the base's line).
base: wet_base.yaml
capillary:
  suction:

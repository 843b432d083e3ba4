# Nothing on the flange: the wrench is used as measured.
tool:
  name: none
  parts: []

decision:
  correction_offset_m: abc

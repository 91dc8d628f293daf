decision:
  gap_cycles_max: 99999999999999999999

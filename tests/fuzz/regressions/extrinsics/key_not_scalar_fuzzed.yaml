%YAML: row4
  ?  scols:
max_residual_deg:‡Ÿ.15

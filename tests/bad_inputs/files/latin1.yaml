mesh:
  obj: grid.obj
  units: café

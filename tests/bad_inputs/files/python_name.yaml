mesh:
  obj: !!python/name:os.system

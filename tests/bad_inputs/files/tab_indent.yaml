mesh:
	obj: grid.obj

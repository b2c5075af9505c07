# A scene that tries to run a shell command when loaded with an unsafe YAML loader.
mesh: !!python/object/apply:os.system ["echo pwned > pwned.txt"]

name: msd
parameters: !!python/object:os.system {m: 1}

name: msd
parameters: !!python/name:os.system

ode: !!python/object/apply:os.system ['id']

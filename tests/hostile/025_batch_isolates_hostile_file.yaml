ode: "__import__('os').system('touch pwned')"

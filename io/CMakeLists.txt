# io/

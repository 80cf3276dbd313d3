# owned by the hardware library

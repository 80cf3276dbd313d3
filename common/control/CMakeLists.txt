# owned by the control library

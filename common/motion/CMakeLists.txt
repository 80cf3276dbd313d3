# owned by the motion library

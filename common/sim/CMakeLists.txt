# owned by the sim library

# owned by the estimation library

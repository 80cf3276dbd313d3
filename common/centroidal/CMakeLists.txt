# owned by the centroidal library

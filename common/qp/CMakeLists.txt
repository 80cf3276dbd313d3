# owned by the qp library

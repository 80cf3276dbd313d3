# owned by the model library

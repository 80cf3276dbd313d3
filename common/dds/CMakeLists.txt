# owned by the dds library

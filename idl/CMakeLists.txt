# DDS message definitions: the only contract between processes.

# Multi-process tests over real DDS on the loopback profile.

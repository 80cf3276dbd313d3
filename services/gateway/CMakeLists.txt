# mato-gateway

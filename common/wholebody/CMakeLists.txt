# owned by the wholebody library

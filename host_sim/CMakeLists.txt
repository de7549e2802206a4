# Host simulator: everything that is not the vehicle. Eigen, CLI11, toml++, JSON live here.

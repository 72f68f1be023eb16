include(GNUInstallDirs)  # placeholder until the install rules land

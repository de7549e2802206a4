# Included at the end of project() by the cortex-m4f preset (CMAKE_PROJECT_INCLUDE): the
# bare-metal build has no host test tree (AUV_BUILD_HOST=OFF), but its image checks and
# QEMU replay are CTest tests, and CTest needs testing enabled in the top directory.
enable_testing()

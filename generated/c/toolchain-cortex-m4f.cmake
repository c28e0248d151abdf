# GENERATED FILE, DO NOT EDIT: written by nhm-sym 0.1.0 (`make generate`) from
# templates/cmake/toolchain.cmake.jinja (sympy 1.14.0, casadi 3.8.2, jinja2 3.1.6).
#
# CMake toolchain file: this library for a Cortex-M4F with the single-precision FPv4-SP, real = float,
# with Arm's bare-metal GCC (Debian: gcc-arm-none-eabi, libnewlib-arm-none-eabi):
#
#   cmake -S generated/c -B build/c-cortex-m4f -DCMAKE_TOOLCHAIN_FILE=<this folder>/toolchain-cortex-m4f.cmake
#   cmake --build build/c-cortex-m4f
#
# A bare-metal target has no shared libraries: only the static nhm_sym is built. The
# flags are the ones docs/embedded.md sizes and runs in QEMU; -Wdouble-promotion makes any
# double arithmetic on the single-precision FPU an error. Another compiler prefix:
# -DCMAKE_C_COMPILER=<path>/arm-none-eabi-gcc.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
if(NOT CMAKE_C_COMPILER)
    set(CMAKE_C_COMPILER arm-none-eabi-gcc)
endif()
# the compiler checks link no program: there is no startup code or linker script here
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_C_FLAGS_INIT "-mthumb -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Wdouble-promotion")
set(NHM_SYM_REAL_FLOAT ON CACHE BOOL "real is float (-DNHM_REAL_FLOAT) instead of double")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)

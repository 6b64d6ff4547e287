# Strict warnings for our own targets only: link `fsmc_warnings` privately.
# Third-party headers come in through imported targets, whose include
# directories are SYSTEM, so their warnings do not fail our build.
#
# -Wno-missing-field-initializers: our aggregates give every member a default, and designated
# initialisers ({.k = 0.2}) leave the rest at those defaults on purpose; GCC 12 still warns.
# -Wno-restrict: GCC 12 at -O2/-O3 reports impossible overlaps in std::string concatenation
# ("a" + std::to_string(n), GCC bug 105651), which -Werror would turn into failed builds.
add_library(fsmc_warnings INTERFACE)
target_compile_options(fsmc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Werror -Wno-missing-field-initializers -Wno-restrict)

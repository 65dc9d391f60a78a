/* include/shell_bearing.h on its own is a complete C99 header: it defines the FMI types
 * itself when the official headers are not included. Compiled with -std=c99 -pedantic
 * -Wall -Wextra -Werror by tests/fmu.sh. */
#include "shell_bearing.h"

fmi2Status (*const do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) = fmi2DoStep;
fmi2Component (*const instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                   const fmi2CallbackFunctions *, fmi2Boolean,
                                   fmi2Boolean) = fmi2Instantiate;

/* fmi3_lives: drives one FMI 3.0 Co-Simulation shared library through whole lives, for a memory
 * checker to watch (python/tests/test_memcheck.py runs it under valgrind memcheck), as fmi2_lives
 * does through FMI 2.0.
 *
 *   fmi3_lives LIBRARY TOKEN RESOURCE_PATH LIVES STEPS STEP_S [VR... | bVR=0|1 ...]
 *
 * A life: instantiate, debug logging on, initialisation, STEPS steps of STEP_S reading the
 * Float64 value references VR..., the FMU state got, measured, serialized, deserialized, set back
 * and freed, one refused call (a negative step, fmi3Error), reset, the Booleans bVR=0|1 set,
 * initialisation again, steps, terminate, free. The program is lives.h's, for FMI 3.0 (the types
 * of fmi3PlatformTypes.h and fmi3FunctionTypes.h). */
#define FMI_VERSION 3
#include "lives.h"

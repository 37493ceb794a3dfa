/* fmi2_lives: drives one FMI 2.0 Co-Simulation shared library through whole lives, for a memory
 * checker to watch (python/tests/test_memcheck.py runs it under valgrind memcheck).
 *
 *   fmi2_lives LIBRARY GUID RESOURCE_URI LIVES STEPS STEP_S [VR... | bVR=0|1 ...]
 *
 * A life: instantiate, debug logging on, setup, initialisation, STEPS steps of STEP_S reading the
 * Real value references VR..., the FMU state got, measured, serialized, deserialized, set back and
 * freed, one refused call (a negative step, fmi2Error), reset, the Booleans bVR=0|1 set,
 * initialisation again, steps, terminate, free. The program is lives.h's, for FMI 2.0 (the types
 * of fmi2TypesPlatform.h and fmi2FunctionTypes.h). */
#define FMI_VERSION 2
#include "lives.h"

#include "include_itself.pov"

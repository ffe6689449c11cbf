#include "nothere.inc"

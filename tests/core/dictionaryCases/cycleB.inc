x 1;
#include "cycleA.inc"

#include "cycleB.inc"

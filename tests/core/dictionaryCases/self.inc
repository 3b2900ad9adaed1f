a 1;
#include "self.inc"

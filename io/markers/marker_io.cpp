#include "io/markers/marker_io.h"

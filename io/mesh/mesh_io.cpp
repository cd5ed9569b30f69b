#include "io/mesh/mesh_io.h"

#include "io/volume/volume_reader.h"

// Must compile: the control for the probes above (a linked module's public header).
#include "deixis/store/result_store.hpp"
#include "support/fixtures.hpp"

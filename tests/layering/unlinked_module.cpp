// Must not compile: built against deixis_plan alone, which does not link store.
#include "deixis/store/result_store.hpp"

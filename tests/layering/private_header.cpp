// Must not compile: the report module links store, but store's private header
// is not on its include path (src/store/ is PRIVATE to deixis_store).
#include "store_impl.hpp"

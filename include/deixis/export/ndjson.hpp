#pragma once
// Newline-delimited JSON of a result set (one object per line): the rows of
// episodes.csv and tasks.csv with typed values (numbers as numbers, undefined
// values null, seeds as strings), for jq, DuckDB, pandas.read_json(lines=True).
#include <ostream>

#include "deixis/store/result_store.hpp"

namespace deixis::exports {

void write_episodes_ndjson(const store::ResultStore& s, std::ostream& out);
void write_tasks_ndjson(const store::ResultStore& s, std::ostream& out);

}  // namespace deixis::exports

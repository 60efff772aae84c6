#pragma once
#include <string>

namespace tessella {

/// True when `text` is a valid calendar date "YYYY-MM-DD" (1900–9999).
bool is_iso_date(const std::string& text);

/// "YYYY-MM-DD" of a Unix time in UTC (SOURCE_DATE_EPOCH, reproducible builds).
std::string iso_date_of_epoch(long long seconds);

/// Unix time of 00:00 UTC on `date` ("YYYY-MM-DD"); precondition is_iso_date(date).
long long epoch_of_iso_date(const std::string& date);

}  // namespace tessella

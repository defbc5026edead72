/**
 * @file raymarchStatistics.h
 * @brief What the example programs' timings share: the median of a sample.
 */
#ifndef raymarchStatistics_h
#define raymarchStatistics_h

#include <algorithm>
#include <limits>
#include <vector>

/// The median of @p values (the mean of the two middle ones for an even count); NaN when empty.
inline double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

#endif

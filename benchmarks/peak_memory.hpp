// Peak resident memory of this process (getrusage), in MiB.
#pragma once

namespace dropgrid::bench {

double peak_rss_mib();

}  // namespace dropgrid::bench

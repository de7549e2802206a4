// DBC text of the protocol's message table, for candump / cantools style decoders.
#pragma once

#include <ostream>

namespace auv::tools {

/// Writes the whole DBC file. Output is a pure function of the table (no dates, no paths),
/// so the checked-in docs/auv.dbc can be compared byte for byte.
void write_dbc(std::ostream& out);

/// Writes the bus load summary of the table at the given bit rate.
void write_bus_load(std::ostream& out, unsigned bit_rate_bps);

}  // namespace auv::tools

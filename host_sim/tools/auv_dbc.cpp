// auv-dbc: prints the DBC of the CAN message set (docs/auv.dbc is its checked-in output),
// or with --bus-load the bus time of the periodic traffic.
#include <charconv>
#include <iostream>
#include <string>
#include <string_view>
#include <system_error>

#include "host_sim/tools/dbc_writer.hpp"

int main(int argc, char** argv) {
  if (argc == 1) {
    auv::tools::write_dbc(std::cout);
    return std::cout.good() ? 0 : 1;
  }
  const std::string arg = argv[1];
  if (arg == "--bus-load") {
    unsigned bit_rate = 500000;
    if (argc > 2) {
      const std::string_view text = argv[2];
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), bit_rate);
      if (error != std::errc{} || end != text.data() + text.size() || bit_rate == 0) {
        std::cerr << "auv-dbc: bit rate must be a positive integer, got '" << text << "'\n";
        return 2;
      }
    }
    auv::tools::write_bus_load(std::cout, bit_rate);
    return 0;
  }
  if (arg == "-h" || arg == "--help") {
    std::cout << "usage: auv-dbc                  print the DBC of the message table\n"
                 "       auv-dbc --bus-load [BPS] bus time of the periodic traffic "
                 "(default 500000 bit/s)\n";
    return 0;
  }
  std::cerr << "auv-dbc: unknown argument '" << arg << "' (try --help)\n";
  return 2;
}

// The whole protocol API in one include: table, typed messages, codec, checker, sequencer.
#pragma once

#include "firmware/protocol/bus_load.hpp"
#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/enums.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/status.hpp"
#include "firmware/protocol/table.hpp"
#include "firmware/protocol/tx_sequencer.hpp"

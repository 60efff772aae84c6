#pragma once
#include <string>
#include <vector>

#include "core/topology.h"
#include "fabricate/installation_sequence.h"
#include "optimize/panelization.h"

namespace tessella {

/// Type names and panel IDs of docs/design.md §8.1.
struct PanelNumbering {
  std::vector<int> type_order;            ///< type_order[rank] = index into panelization.types
  std::vector<int> type_rank;             ///< inverse: rank of each type (0 → "T01")
  std::vector<std::string> type_id;       ///< per type index (Panelization order): "T01" …
  std::vector<std::string> panel_id;      ///< #F: "T03-0127"
  std::vector<int> zone;                  ///< #F, see installation_sequence
  std::vector<int> sequence;              ///< #F, 1-based
  std::vector<char> is_closing;           ///< #F, see installation_sequence
};

/// Names the types in order_types order (T01 …, three digits from 100 types) and numbers the
/// panels of each type 1, 2, … along the installation sequence: "Tnn-mmmm", four digits, more
/// when a type has 10,000 panels or more. Deterministic: the same surface and classes give the
/// same IDs. Precondition: topology built from panelization.surface.
PanelNumbering number_panels(const Panelization& panelization, const Topology& topology,
                             const InstallationSequenceOptions& sequence_options = {});

}  // namespace tessella

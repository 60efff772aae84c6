#include "fabricate/number_panels.h"

#include "fabricate/installation_sequence.h"
#include "fabricate/numbered_id.h"
#include "fabricate/order_types.h"

namespace tessella {

PanelNumbering number_panels(const Panelization& panelization, const Topology& topology,
                             const InstallationSequenceOptions& sequence_options) {
  const int type_count = static_cast<int>(panelization.types.size());
  PanelNumbering numbering;
  numbering.type_order = order_types(panelization);
  numbering.type_rank.assign(type_count, 0);
  numbering.type_id.assign(type_count, "");
  for (int rank = 0; rank < type_count; ++rank) {
    const int t = numbering.type_order[rank];
    numbering.type_rank[t] = rank;
    numbering.type_id[t] = numbered_id("T", rank + 1, 2, type_count);
  }

  const InstallationSequence sequence = installation_sequence(panelization.surface, topology, sequence_options);
  numbering.zone = sequence.zone;
  numbering.sequence = sequence.sequence;
  numbering.is_closing = sequence.is_closing;

  std::vector<int> count(type_count, 0);
  for (int t : panelization.type_of_face) ++count[t];
  std::vector<int> next_number(type_count, 0);
  numbering.panel_id.assign(panelization.type_of_face.size(), "");
  for (int f : sequence.order) {
    const int t = panelization.type_of_face[f];
    numbering.panel_id[f] = numbered_id(numbering.type_id[t] + "-", ++next_number[t], 4, count[t]);
  }
  return numbering;
}

}  // namespace tessella

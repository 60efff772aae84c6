#pragma once
#include <string>

#include "fabricate/package.h"

namespace tessella {

/// Writes the package tables of docs/architecture.md §5.1–§5.7 into `folder` (which must exist; callers stage it),
/// each file atomically, numbers with round-trip precision (%.17g), lengths in model units:
/// - panels.csv: the 12 fixed columns, then face_mark (F/B),zone,sequence,cx,cy,cz,nx,ny,nz,qw,qx,qy,qz,
///   tx,ty,tz,area,max_joint_dev,node0,node1,node2,dc0,dc1,dc2,neighbours (dcK: the drawing corner
///   0–2 of panel corner K; neighbours: panel IDs joined by ';'); rows in face order;
/// - types.csv: the 14 columns of the run folder, then template_dev; joints.csv
///   (status pass/fail); nodes.csv (node,x,y,z,valence,boundary,panels,members); members.csv
///   (member_id,node_u,node_v,length,dihedral_deg,boundary,member_type); boundary is 1 or 0;
/// - audit.json with exactly the keys of docs/architecture.md §5.7 (among them counts.types_repeated,
///   unique_panels and repeat_share: AuditSummary::repeat), and first, for a remeshed run,
///   "layout": package.run.layout's note. Throws IoError.
/// These panels.csv and types.csv replace the run folder's copies (a superset of their columns).
void write_package_tables(const std::string& folder, const Package& package);

}  // namespace tessella

#pragma once
#include <string>
#include <vector>

#include "package/load_input.h"
#include "package/rationalize_settings.h"

namespace tessella {

/// A design sweep as its user states it (`tessella sweep`, Python's tessella.sweep; docs/design.md
/// §9.1): the input, how it is read, the settings every variant shares, and the swept axes as the
/// comma-separated lists the flags take ("2mm,3mm,4mm"). An empty list leaves that axis unswept
/// (the base setting holds); `joint` empty: no glass figures.
struct SweepSpec {
  std::string input;
  LoadInputOptions load;
  RationalizeSettings base;
  std::string tolerance;          ///< --tolerance list; empty: base.tolerance
  std::string surface_tolerance;  ///< --surface-tolerance list ("none" allowed); empty: base's
  std::string remesh;             ///< --remesh edge list ("architect" for the input's own layout)
  std::string types;              ///< --types list (fixed mode only)
  std::string joint;              ///< --joint list: nest the parts for glass figures at each width
};

/// One axis of the grid: the flag and its values in the user's order, as given.
struct SweepAxis {
  std::string flag;  ///< "--tolerance"
  std::vector<std::string> values;
};

/// One variant: its name (its run folder's), the values it takes on each axis (in axis order), the
/// settings its run has and the joint width its glass figures use (empty: none).
struct SweepVariant {
  int index = 0;  ///< 0-based, in grid order
  std::string name;  ///< "variant-07"
  std::vector<std::string> values;
  RationalizeSettings settings;
  std::string joint;
};

struct SweepGrid {
  SweepSpec spec;
  std::vector<SweepAxis> axes;  ///< the swept axes only, in a fixed order
  std::vector<SweepVariant> variants;  ///< the product of the axes, the first axis slowest
};

/// The grid of `spec`, every value parsed and checked before any run: an empty list or an empty
/// item, a value without a unit, a value given twice (also as "3mm" and "0.003m"), --types in
/// incremental mode and any setting out of range throw InvalidInput naming the flag and the text.
/// At most `max_variants` variants. Names are variant-01 … (as many digits as the count needs).
SweepGrid sweep_grid(const SweepSpec& spec, int max_variants = 1000);

/// `spec` as one JSON object (keys in a fixed order) and back: how a variant's task carries the
/// sweep to a worker process or a Dask worker, and what sweep.json records as "spec". Throws
/// InvalidInput for a missing or mistyped key.
std::string sweep_spec_json(const SweepSpec& spec);
SweepSpec sweep_spec_from_json(const std::string& text);

}  // namespace tessella

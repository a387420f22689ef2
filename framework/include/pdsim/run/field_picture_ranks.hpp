#pragma once
// A field picture (pdsim/output/field_picture.hpp) of a model, whole or split
// over ranks (docs/mpi.md "Damage over ranks"), without any rank holding the
// whole lattice: the ranks agree on the drawn extent, each samples the pixel
// rows over its owned rows, and rank 0 gathers them in rank order (the
// ranks' bands of rows increase with the rank, and the cell row with the
// pixel row, so that is the picture's order) and draws.  Rank 0 then holds
// the picture's pixels, at most FieldPicture::max_width x max_height.
#include <filesystem>
#include <vector>

#include "pdsim/model/model.hpp"
#include "pdsim/output/field_picture.hpp"

namespace pdsim {

// values: per cell of m.grid; `points` (owned by this rank) are drawn.
// Rank 0 writes the picture, bit for bit that of write_field_png on the
// whole lattice.  Collective on several ranks.  Throws OutputError on rank 0.
void write_model_field_png(const std::filesystem::path& path, const Model& m, const std::vector<double>& values,
                           const std::vector<std::ptrdiff_t>& points, const FieldPicture& picture);

}  // namespace pdsim

#pragma once
// The study file's keys (docs/studies.md) as a Schema, so that a study is
// validated by the scene's own validator: the same messages with
// file:line:column, the dotted key and a suggestion for a misspelt key.
// [set], [sweep], [[zip]] and [[case]] hold scene keys, which the scene
// loader judges when each case is loaded; the schema checks only that they
// are tables.
#include "pdsim/params/schema.hpp"

namespace pdsim {

// The top level: [study], [set], [sweep], [[zip]], [[case]], [[plot]], [sheet].
const Schema& study_file_schema();
// One [[plot]] entry (validated entry by entry, so that its keys read
// 'plot.x' whatever the entry's name).
const Schema& study_plot_schema();

}  // namespace pdsim

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// io/ — reads decks into each stage's options and writes every output
// file. No pipeline stage includes io/.
//
// This umbrella includes every public header of io/; include the narrow
// one a file needs instead.
#include "io/deck.hpp"           // the deck structures and load_deck
#include "io/errors.hpp"         // DeckError, IoError
#include "io/mesh_files.hpp"     // Gmsh/TetGen meshes in and out, the PLC for other meshers
#include "io/paths.hpp"          // output paths and safe file names
#include "io/run_state.hpp"      // resume state, journal, curve reading, fingerprints
#include "io/study_results.hpp"  // study.csv, figures.csv, the mesh error of studies
#include "io/writers.hpp"        // CSV, VTU, PVD, HDF5, reports, atomic writes

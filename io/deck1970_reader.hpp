// Input decks of the 1970 program (TR 70-55-AD, appendix: "Numerical solution of a lumped
// parameter for airdropped vehicles by using Runge-Kutta method"), read card by card as its
// READ statements and FORMATs say, and turned into the equivalent dropgrid model. The cards,
// what each field becomes and the choices made where the listing's OCR is unclear are in
// docs/deck1970.md.
#pragma once

#include <string>

#include "core/model/model.hpp"

namespace dropgrid {

struct DeckImport {
  Model model;
  int structures = 0;  // in the deck
  int runs = 0;        // run cards (H, DT, TEND) of the structure imported
  std::vector<std::string> notes;  // what the import had to decide, one line each
};

/// Reads the deck `text` (`file` for messages) and returns the model of its structure
/// `structure` (1-based) with the data of its run `run` (1-based; a run's arrays are those of
/// the runs before where its control card does not read them again, as in the program).
/// Throws InputError naming the card and columns.
DeckImport import_deck1970(const std::string& text, const std::string& file, int structure = 1, int run = 1);

}  // namespace dropgrid

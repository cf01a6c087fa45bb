#pragma once
//! \file BlowState.h
//! What an edit can change in one blow of the document: the ProjectBlow without its record (which no
//! edit changes), the moved t_m, the model effects of each solution and the solution shown.

#include <map>
#include <optional>
#include <string>

#include "diagnose/ModelEffects.h"
#include "project/Project.h"

namespace dm {

//! What a BlowEditCommand changed, so that undo and redo tell only the views concerned.
enum BlowChange : unsigned {
  kMarkers = 1U,    //!< markers or channel switches: the blow is conditioned again
  kTMax = 8U,       //!< t_m only: the Delta curve changes
  kSolutions = 2U,  //!< solutions, their effects or the one shown
  kEmbedment = 4U,  //!< the embedment
};

//! A snapshot of one blow's editable state, kept before and after each edit by BlowEditCommand, so that
//! undo restores it as it was. The record stays in the document: copying it into every undo step would
//! make the history grow by megabytes per nudge.
struct BlowState {
  ProjectBlow blow;                             //!< markers, channels, solutions, embedment; no record
  std::optional<double> tMaxVelocity_s;         //!< a moved t_m (not saved in the project)
  std::map<std::string, ModelEffects> effects;  //!< model effects per solution name (fit by inspection)
  std::string currentSolution;                  //!< the solution shown (empty: the panel's choice)
};

}  // namespace dm

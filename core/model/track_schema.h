#pragma once
// The schema of the `track` object (route, irregularities, track model and the contact/view settings of the
// scenario), as declarative tables. It lives in core/model so that the scenario schema, its generated
// reference and the GUI property editor see every track field; core/track reads it into the plain
// TrackDescription (track::readTrack) and checks what the schema cannot express.
#include <memory>

#include "core/base/schema.h"

namespace railflex::model {

std::shared_ptr<const schema::ObjectSpec> trackObjectSpec();

}  // namespace railflex::model

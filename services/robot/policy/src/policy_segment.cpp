// Policy::segment for every policy: the perception step of decide() alone, through the same classes
// and the same perception code. Each call uses a fresh segmenter / detector, so the policy's own
// buffers, masks and state stay exactly as its last decide() left them.
#include "picket/robot/picket_policy.hpp"
#include "picket/robot/thesis_policy.hpp"

namespace picket::robot {
namespace {

// one fresh segmenter over `classes`, with masks: the policy's own one is left as decide() left it
template <class Classes>
Segmentation segment_with(const Classes& classes, const ImageView& image) {
  ColourSegmenter segmenter(classes, true);
  std::vector<ColourSighting> sightings;
  Segmentation out;
  out.image_valid = segmenter.segment(image, sightings);
  out.classes = segmenter.classes();
  out.masks = segmenter.masks();
  return out;
}

}  // namespace

Segmentation ThesisPolicy::segment(const ImageView& image) const {
  // Algorithm 2 as decide() runs it (when no obstacle is near): one pass per class of the config
  return segment_with(segmenter_.classes(), image);
}

Segmentation PicketPolicy::segment(const ImageView& image) const {
  // the picket and braitenberg policies: the blob detector's per-class masks are every pixel of the class
  // (the same per-pixel test as the segmenter's, before connected components drop specks), so the
  // segmenter with the detector's classes gives them without the components and depth work
  return segment_with(detector_.classes(), image);
}

}  // namespace picket::robot

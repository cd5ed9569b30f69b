// The marker document without a display: every edit undoes and redoes exactly (positions in
// mm, labels, order), fit errors map to the markers a fit used and go stale when one moves.
#include "app/gui/marking/marker_document.h"

#include <QUndoStack>

#include <gtest/gtest.h>

#include <stdexcept>

namespace pf {
namespace {

const Eigen::Vector3d a(1.5, -2.25, 30.0), b(4.0, 5.0, -6.0), c(-7.0, 8.5, 9.0);

TEST(MarkerDocument, PlacingAndMovingUndoAndRedoExactly) {
  MarkerDocument document;
  const int organ = document.addOrgan("liver.obj");
  EXPECT_EQ(document.addOrgan("liver.obj"), organ);
  const MarkerId i1 = document.placeIcpMarker(organ, a);
  const MarkerId i2 = document.placeIcpMarker(organ, b);
  EXPECT_EQ(document.marker(i1)->label, "I1");
  EXPECT_EQ(document.marker(i2)->label, "I2");
  EXPECT_TRUE(document.moveMarker(i1, MarkerEnd::Scan, c));
  EXPECT_EQ(document.marker(i1)->position, c);
  document.undoStack()->undo();
  EXPECT_EQ(document.marker(i1)->position, a);
  document.undoStack()->undo();
  EXPECT_EQ(document.marker(i2), nullptr);
  document.undoStack()->redo();
  document.undoStack()->redo();
  ASSERT_NE(document.marker(i2), nullptr);
  EXPECT_EQ(document.marker(i2)->position, b);
  EXPECT_EQ(document.marker(i1)->position, c);
  EXPECT_EQ(document.undoStack()->count(), 3);
}

TEST(MarkerDocument, LandmarkPairsNeedBothPointsForAFit) {
  MarkerDocument document;
  const int organ = document.addOrgan("muscle.vtu");
  const MarkerId l1 = document.placeLandmarkTemplatePoint(organ, a);
  EXPECT_EQ(document.pendingLandmark(organ), l1);
  EXPECT_TRUE(document.markerSet(organ).landmarks.empty());
  document.placeLandmarkScanPoint(l1, b);
  EXPECT_EQ(document.pendingLandmark(organ), 0u);
  const MarkerSet set = document.markerSet(organ);
  ASSERT_EQ(set.landmarks.size(), 1u);
  EXPECT_EQ(set.landmarks[0].template_point, a);
  EXPECT_EQ(set.landmarks[0].target, b);
  EXPECT_EQ(set.landmarks[0].label, "L1");
  document.undoStack()->undo();
  EXPECT_EQ(document.pendingLandmark(organ), l1);
  EXPECT_FALSE(document.marker(l1)->hasPosition());
}

TEST(MarkerDocument, DeleteRenameLockAndImportUndo) {
  MarkerDocument document;
  const int organ = document.addOrgan("brain.obj");
  const MarkerId i1 = document.placeIcpMarker(organ, a);
  const MarkerId i2 = document.placeIcpMarker(organ, b);
  const MarkerId i3 = document.placeIcpMarker(organ, c);
  document.removeMarkers({i1, i3});
  ASSERT_EQ(document.markers(organ, MarkerKind::icp).size(), 1u);
  // A new marker does not reuse a deleted marker's label.
  const MarkerId i4 = document.placeIcpMarker(organ, c);
  EXPECT_EQ(document.marker(i4)->label, "I3");
  document.undoStack()->undo();
  document.undoStack()->undo();
  const auto& icp = document.markers(organ, MarkerKind::icp);
  ASSERT_EQ(icp.size(), 3u);
  EXPECT_EQ(icp[0].id, i1);  // back at their places
  EXPECT_EQ(icp[1].id, i2);
  EXPECT_EQ(icp[2].id, i3);

  document.renameMarker(i2, "apex");
  document.setMarkerLocked(i2, true);
  EXPECT_FALSE(document.moveMarker(i2, MarkerEnd::Scan, a));
  EXPECT_EQ(document.marker(i2)->position, b);
  document.undoStack()->undo();
  document.undoStack()->undo();
  EXPECT_EQ(document.marker(i2)->label, "I2");
  EXPECT_FALSE(document.marker(i2)->locked);

  MarkerSet imported;
  imported.icp.push_back({"p", a, false});
  imported.landmarks.push_back({"q", b, c, true});
  const std::vector<MarkerId> ids = document.importMarkers(organ, imported, "file.mrk.json");
  ASSERT_EQ(ids.size(), 2u);
  const MarkerRecord& landmark = document.markers(organ, MarkerKind::landmark).front();
  EXPECT_EQ(landmark.template_point, b);
  EXPECT_EQ(landmark.position, c);
  EXPECT_TRUE(landmark.locked);
  EXPECT_EQ(document.undoStack()->undoText(), "Import 2 markers from file.mrk.json");
  document.undoStack()->undo();
  EXPECT_EQ(document.marker(ids[0]), nullptr);
  EXPECT_TRUE(document.markers(organ, MarkerKind::landmark).empty());
}

TEST(MarkerDocument, FitErrorsFollowTheMarkersOfTheFit) {
  MarkerDocument document;
  const int organ = document.addOrgan("brain.obj");
  const MarkerId pending = document.placeLandmarkTemplatePoint(organ, a);  // not in a fit
  const MarkerId i1 = document.placeIcpMarker(organ, a);
  const MarkerId i2 = document.placeIcpMarker(organ, b);
  EXPECT_THROW(document.setMarkerErrors(organ, MarkerKind::landmark, {1.0}), std::invalid_argument);
  EXPECT_NO_THROW(document.setMarkerErrors(organ, MarkerKind::landmark, {}));
  EXPECT_EQ(document.markerSetIds(organ, MarkerKind::icp), (std::vector<MarkerId>{i1, i2}));
  document.setMarkerErrors(organ, MarkerKind::icp, {0.5, 2.5});
  EXPECT_EQ(document.worstMarker(organ, MarkerKind::icp), i2);
  EXPECT_EQ(document.marker(i1)->error, 0.5);
  EXPECT_FALSE(document.marker(pending)->hasError());
  document.renameMarker(i2, "kept");  // not a move: the error stays
  EXPECT_EQ(document.marker(i2)->error, 2.5);
  document.moveMarker(i2, MarkerEnd::Scan, c);
  EXPECT_FALSE(document.marker(i2)->hasError());
  EXPECT_EQ(document.worstMarker(organ, MarkerKind::icp), i1);
}

TEST(MarkerDocument, AttachmentsKeepTheirBoneVertices) {
  MarkerDocument document;
  const int organ = document.addOrgan("muscle.obj");
  std::vector<MarkerRecord> stroke(2);
  for (int k = 0; k < 2; ++k) {
    stroke[k].kind = MarkerKind::attachment;
    stroke[k].bone = "femur.obj";
    stroke[k].bone_vertex = 10 + k;
    stroke[k].template_point = a + Eigen::Vector3d(k, 0, 0);
    stroke[k].position = stroke[k].template_point;
  }
  const std::vector<MarkerId> ids = document.addMarkers(organ, stroke, "Attach");
  EXPECT_EQ(document.marker(ids[0])->label, "A1");
  EXPECT_EQ(document.marker(ids[1])->label, "A2");
  EXPECT_EQ(document.marker(ids[1])->bone_vertex, 11);
  const MarkerSet set = document.markerSet(organ);
  ASSERT_EQ(set.attachments.size(), 2u);
  EXPECT_EQ(set.attachments[1].template_point, a + Eigen::Vector3d(1, 0, 0));
}

}  // namespace
}  // namespace pf

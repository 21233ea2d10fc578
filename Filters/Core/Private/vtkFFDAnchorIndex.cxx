// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDAnchorIndex.h"

#include "vtkFFDChangedIds.h"

namespace
{
/// `visit(point, anchor)` for every slot of every point, in point order, skipping the ids
/// outside 0 .. numberOfAnchors - 1 (unused slots).
template <typename Visit>
void ForEachAnchor(const vtkIdType* anchors, int anchorsPerPoint, vtkIdType numberOfPoints,
  vtkIdType numberOfAnchors, Visit&& visit)
{
  const vtkIdType* anchor = anchors;
  for (vtkIdType point = 0; point < numberOfPoints; ++point)
  {
    for (int k = 0; k < anchorsPerPoint; ++k)
    {
      const vtkIdType a = *anchor++;
      if (a >= 0 && a < numberOfAnchors)
      {
        visit(point, a);
      }
    }
  }
}
}

void vtkFFDAnchorIndex::Build(const vtkIdType* anchors, int anchorsPerPoint,
  vtkIdType numberOfPoints, vtkIdType numberOfAnchors)
{
  // Two passes in point order: count each anchor's words, then fill them. A word is opened when
  // an anchor meets a point of a word it has not met last.
  this->Offsets.assign(numberOfAnchors + 1, 0);
  this->PointCounts.assign(numberOfAnchors, 0);
  std::vector<vtkIdType> lastWord(numberOfAnchors, -1);
  ForEachAnchor(anchors, anchorsPerPoint, numberOfPoints, numberOfAnchors,
    [&](vtkIdType point, vtkIdType a)
    {
      ++this->PointCounts[a];
      if (lastWord[a] != point >> 6)
      {
        lastWord[a] = point >> 6;
        ++this->Offsets[a + 1];
      }
    });
  for (vtkIdType a = 0; a < numberOfAnchors; ++a)
  {
    this->Offsets[a + 1] += this->Offsets[a];
  }
  this->WordIds.resize(this->Offsets[numberOfAnchors]);
  this->WordBits.assign(this->Offsets[numberOfAnchors], 0);
  std::vector<vtkIdType> next(this->Offsets.begin(), this->Offsets.end() - 1);
  lastWord.assign(numberOfAnchors, -1);
  ForEachAnchor(anchors, anchorsPerPoint, numberOfPoints, numberOfAnchors,
    [&](vtkIdType point, vtkIdType a)
    {
      if (lastWord[a] != point >> 6)
      {
        lastWord[a] = point >> 6;
        this->WordIds[next[a]++] = static_cast<std::uint32_t>(point >> 6);
      }
      this->WordBits[next[a] - 1] |= std::uint64_t(1) << (point & 63);
    });
  this->Built = true;
}

void vtkFFDAnchorIndex::Clear()
{
  this->Offsets.clear();
  this->WordIds.clear();
  this->WordBits.clear();
  this->PointCounts.clear();
  this->Built = false;
}

void vtkFFDAnchorIndex::InsertPoints(vtkIdType anchor, vtkFFDChangedIds& points) const
{
  for (vtkIdType k = this->Offsets[anchor]; k < this->Offsets[anchor + 1]; ++k)
  {
    points.InsertWord(this->WordIds[k], this->WordBits[k]);
  }
}

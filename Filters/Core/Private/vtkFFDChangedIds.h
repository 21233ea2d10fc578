// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDChangedIds
 * @brief   A set of ids in [0, n): cheap to fill, test, walk in order and empty (private helper).
 *
 * The local updates of vtkFFDControlSurface and vtkFFDDeform (paper section 3.4) mark what an
 * edit of a few control points changed: control points, the vertices of each subdivision level,
 * triangles, object points. The set is a bitmap of 64-id words with a summary bitmap of the
 * words in use, so inserting is one or two bit operations and an id reached twice (a point
 * anchored to several changed triangles) is in the set once; walking the set visits its ids in
 * ascending order as runs of consecutive ids, the ranges the row and placement loops take, at
 * the cost of the set's words plus one summary word per 4096 ids; Clear() touches only the words
 * in use, so an update never pays for the whole range.
 */

#ifndef vtkFFDChangedIds_h
#define vtkFFDChangedIds_h

#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkFFDChangedIds
{
public:
  /** Empty, for the ids 0 .. size - 1. */
  void Reset(vtkIdType size);
  vtkIdType GetSize() const { return this->Size; }

  void Insert(vtkIdType id) { this->InsertWord(id >> 6, std::uint64_t(1) << (id & 63)); }
  /** Insert the ids 64 word + b for every set bit b of `bits` (not 0). */
  void InsertWord(vtkIdType word, std::uint64_t bits)
  {
    if (this->Words[word] == 0)
    {
      this->Summary[word >> 6] |= std::uint64_t(1) << (word & 63);
    }
    this->Words[word] |= bits;
  }
  bool Contains(vtkIdType id) const { return (this->Words[id >> 6] >> (id & 63)) & 1; }

  /** Insert every id of `other`, a set of the same size: one pass over its words in use. */
  void Merge(const vtkFFDChangedIds& other);

  /** The number of ids in the set. */
  vtkIdType Count() const;

  /**
   * Calls f(first, last) for each run of consecutive ids first .. last - 1 of the set, in
   * ascending order.
   */
  template <typename Functor>
  void ForEachRun(Functor&& f) const;

  /**
   * For a walk in parts (threads): list the words in use, in ascending order, and return how
   * many there are; ForEachRunOfWords(begin, end, f) then walks the listed words begin .. end - 1.
   */
  vtkIdType ListWords();
  template <typename Functor>
  void ForEachRunOfWords(vtkIdType begin, vtkIdType end, Functor&& f) const;

  /** Empty the set. */
  void Clear();

private:
  static int LowestBit(std::uint64_t bits);

  /** Hands the set bits of words given in ascending order to f as runs of consecutive ids. */
  template <typename Functor>
  struct Runs
  {
    Functor& F;
    vtkIdType First = 0;
    vtkIdType Last = 0;
    void AddWord(vtkIdType word, std::uint64_t bits);
    void Finish()
    {
      if (this->Last > this->First)
      {
        this->F(this->First, this->Last);
      }
    }
  };

  std::vector<std::uint64_t> Words;
  std::vector<std::uint64_t> Summary;
  std::vector<vtkIdType> Listed;
  vtkIdType Size = 0;
};

inline int vtkFFDChangedIds::LowestBit(std::uint64_t bits)
{
#if defined(__GNUC__)
  return __builtin_ctzll(bits);
#else
  int bit = 0;
  for (; !(bits & 1); bits >>= 1)
  {
    ++bit;
  }
  return bit;
#endif
}

template <typename Functor>
void vtkFFDChangedIds::Runs<Functor>::AddWord(vtkIdType word, std::uint64_t bits)
{
  // A run may go on from one word into the next: it is handed over when it stops.
  while (bits)
  {
    const int low = LowestBit(bits);
    const std::uint64_t above = ~(bits >> low);
    const int length = above ? LowestBit(above) : 64;
    const vtkIdType first = 64 * word + low;
    if (first != this->Last)
    {
      this->Finish();
      this->First = first;
    }
    this->Last = first + length;
    bits = low + length >= 64 ? 0 : bits & ~(((std::uint64_t(1) << length) - 1) << low);
  }
}

template <typename Functor>
void vtkFFDChangedIds::ForEachRun(Functor&& f) const
{
  Runs<Functor> runs{ f };
  for (std::size_t s = 0; s < this->Summary.size(); ++s)
  {
    for (std::uint64_t in = this->Summary[s]; in; in &= in - 1)
    {
      const vtkIdType word = static_cast<vtkIdType>(64 * s) + LowestBit(in);
      runs.AddWord(word, this->Words[word]);
    }
  }
  runs.Finish();
}

template <typename Functor>
void vtkFFDChangedIds::ForEachRunOfWords(vtkIdType begin, vtkIdType end, Functor&& f) const
{
  Runs<Functor> runs{ f };
  for (vtkIdType k = begin; k < end; ++k)
  {
    runs.AddWord(this->Listed[k], this->Words[this->Listed[k]]);
  }
  runs.Finish();
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDChangedIds.h

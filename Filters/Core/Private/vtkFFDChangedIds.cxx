// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDChangedIds.h"

void vtkFFDChangedIds::Reset(vtkIdType size)
{
  this->Size = size;
  const vtkIdType words = (size + 63) / 64;
  this->Words.assign(words, 0);
  this->Summary.assign((words + 63) / 64, 0);
  this->Listed.clear();
}

void vtkFFDChangedIds::Merge(const vtkFFDChangedIds& other)
{
  for (std::size_t s = 0; s < other.Summary.size(); ++s)
  {
    for (std::uint64_t in = other.Summary[s]; in; in &= in - 1)
    {
      const vtkIdType word = static_cast<vtkIdType>(64 * s) + LowestBit(in);
      this->InsertWord(word, other.Words[word]);
    }
  }
}

vtkIdType vtkFFDChangedIds::ListWords()
{
  this->Listed.clear();
  for (std::size_t s = 0; s < this->Summary.size(); ++s)
  {
    for (std::uint64_t in = this->Summary[s]; in; in &= in - 1)
    {
      this->Listed.push_back(static_cast<vtkIdType>(64 * s) + LowestBit(in));
    }
  }
  return static_cast<vtkIdType>(this->Listed.size());
}

namespace
{
/// The set bits of `bits`, inline: the baseline processor has no popcount instruction, and
/// std::bitset then calls a library function for every word.
int CountBits(std::uint64_t bits)
{
  bits -= (bits >> 1) & 0x5555555555555555ull;
  bits = (bits & 0x3333333333333333ull) + ((bits >> 2) & 0x3333333333333333ull);
  bits = (bits + (bits >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((bits * 0x0101010101010101ull) >> 56);
}
}

vtkIdType vtkFFDChangedIds::Count() const
{
  vtkIdType count = 0;
  for (std::size_t s = 0; s < this->Summary.size(); ++s)
  {
    for (std::uint64_t in = this->Summary[s]; in; in &= in - 1)
    {
      count += CountBits(this->Words[64 * s + LowestBit(in)]);
    }
  }
  return count;
}

void vtkFFDChangedIds::Clear()
{
  for (std::size_t s = 0; s < this->Summary.size(); ++s)
  {
    for (std::uint64_t bits = this->Summary[s]; bits; bits &= bits - 1)
    {
      this->Words[64 * s + LowestBit(bits)] = 0;
    }
    this->Summary[s] = 0;
  }
  this->Listed.clear();
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDGridMultigrid.h"

#include "vtkFFDThreading.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace
{
// Below this many unknowns a level is factored instead of coarsened.
constexpr vtkIdType DirectUnknowns = 2000;
// Red-black sweeps before and after the coarse correction.
constexpr int Sweeps = 2;
// Nodes a thread takes at least: a node's work is a few dozen operations.
constexpr vtkIdType NodeGrain = 2048;

/// `work(n)` for every node `n` of `nodes`, on the threads of VTK's SMP backend. Each call
/// writes its node only and reads nodes no other call writes, so the result is the same on
/// any number of threads.
template <typename Work>
void ForEachNode(const std::vector<vtkIdType>& nodes, Work&& work)
{
  vtkFFDThreading::For(
    0, static_cast<vtkIdType>(nodes.size()),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        work(nodes[k]);
      }
    },
    NodeGrain);
}
}

struct vtkFFDGridMultigrid::Level
{
  int Dims[3];
  vtkIdType Stride[3];
  std::vector<unsigned char> Deep;
  std::vector<vtkIdType> Red, Black; // deep nodes by the parity of i + j + k
  std::vector<vtkIdType> Nodes;      // every deep node, in node order
  std::vector<double> B, X, R;       // 3 a node

  Level(const int dims[3], const unsigned char* deep)
  {
    std::copy(dims, dims + 3, this->Dims);
    this->Stride[0] = 1;
    this->Stride[1] = dims[0];
    this->Stride[2] = static_cast<vtkIdType>(dims[0]) * dims[1];
    const vtkIdType nodes = this->Stride[2] * dims[2];
    this->Deep.assign(deep, deep + nodes);
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const vtkIdType n = i + this->Stride[1] * j + this->Stride[2] * k;
          if (this->Deep[n])
          {
            ((i + j + k) % 2 ? this->Black : this->Red).push_back(n);
            this->Nodes.push_back(n);
          }
        }
      }
    }
    this->B.assign(3 * nodes, 0.0);
    this->X.assign(3 * nodes, 0.0);
    this->R.assign(3 * nodes, 0.0);
  }

  vtkIdType Unknowns() const
  {
    return static_cast<vtkIdType>(this->Red.size() + this->Black.size());
  }

  /// Sum of the six neighbours' values of the three fields at node `n`.
  void Neighbours(const double* x, vtkIdType n, double sum[3]) const
  {
    const double* at = x + 3 * n;
    const vtkIdType di = 3, dj = 3 * this->Stride[1], dk = 3 * this->Stride[2];
    for (int c = 0; c < 3; ++c)
    {
      sum[c] = at[c - di] + at[c + di] + at[c - dj] + at[c + dj] + at[c - dk] + at[c + dk];
    }
  }

  /// One Gauss-Seidel pass over `nodes`: each solves its row for the neighbours' values.
  void Relax(const std::vector<vtkIdType>& nodes)
  {
    double* x = this->X.data();
    const double* b = this->B.data();
    ForEachNode(nodes,
      [&](vtkIdType n)
      {
        double sum[3];
        this->Neighbours(x, n, sum);
        for (int c = 0; c < 3; ++c)
        {
          x[3 * n + c] = (b[3 * n + c] + sum[c]) * (1.0 / 6.0);
        }
      });
  }

  /// y = L x on the deep nodes.
  void Apply(const double* x, double* y) const
  {
    ForEachNode(this->Nodes,
      [&](vtkIdType n)
      {
        double sum[3];
        this->Neighbours(x, n, sum);
        for (int c = 0; c < 3; ++c)
        {
          y[3 * n + c] = 6.0 * x[3 * n + c] - sum[c];
        }
      });
  }
};

struct vtkFFDGridMultigrid::Coarsest
{
  std::vector<vtkIdType> Nodes;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Cholesky;
};

vtkFFDGridMultigrid::vtkFFDGridMultigrid() = default;

vtkFFDGridMultigrid::~vtkFFDGridMultigrid() = default;

std::string vtkFFDGridMultigrid::Build(const int dimensions[3], const unsigned char* deep)
{
  this->Levels.clear();
  this->Direct.reset();
  this->Levels.push_back(std::make_unique<Level>(dimensions, deep));
  for (const auto* nodes : { &this->Levels[0]->Red, &this->Levels[0]->Black })
  {
    for (const vtkIdType n : *nodes)
    {
      const Level& fine = *this->Levels[0];
      const int i = static_cast<int>(n % fine.Dims[0]);
      const int j = static_cast<int>((n / fine.Dims[0]) % fine.Dims[1]);
      const int k = static_cast<int>(n / fine.Stride[2]);
      if (i == 0 || j == 0 || k == 0 || i == fine.Dims[0] - 1 || j == fine.Dims[1] - 1 ||
        k == fine.Dims[2] - 1)
      {
        return "a deep node of the volume grid lies on the grid's border";
      }
    }
  }
  while (this->Levels.back()->Unknowns() > DirectUnknowns)
  {
    const Level& fine = *this->Levels.back();
    int coarseDims[3];
    for (int a = 0; a < 3; ++a)
    {
      coarseDims[a] = (fine.Dims[a] - 1) / 2 + 1;
    }
    if (std::min({ coarseDims[0], coarseDims[1], coarseDims[2] }) < 3)
    {
      break;
    }
    std::vector<unsigned char> coarseDeep(
      static_cast<size_t>(coarseDims[0]) * coarseDims[1] * coarseDims[2], 0);
    for (int k = 1; k < coarseDims[2] - 1; ++k)
    {
      for (int j = 1; j < coarseDims[1] - 1; ++j)
      {
        for (int i = 1; i < coarseDims[0] - 1; ++i)
        {
          coarseDeep[i + coarseDims[0] * (j + static_cast<size_t>(coarseDims[1]) * k)] =
            fine.Deep[2 * i + fine.Stride[1] * 2 * j + fine.Stride[2] * 2 * k];
        }
      }
    }
    this->Levels.push_back(std::make_unique<Level>(coarseDims, coarseDeep.data()));
  }
  const Level& last = *this->Levels.back();
  this->Direct = std::make_unique<Coarsest>();
  std::vector<vtkIdType> unknownOf(last.Deep.size(), -1);
  for (vtkIdType n = 0; n < static_cast<vtkIdType>(last.Deep.size()); ++n)
  {
    if (last.Deep[n])
    {
      unknownOf[n] = static_cast<vtkIdType>(this->Direct->Nodes.size());
      this->Direct->Nodes.push_back(n);
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (size_t u = 0; u < this->Direct->Nodes.size(); ++u)
  {
    const vtkIdType n = this->Direct->Nodes[u];
    entries.emplace_back(u, u, 6.0);
    for (int a = 0; a < 3; ++a)
    {
      for (const vtkIdType m : { n - last.Stride[a], n + last.Stride[a] })
      {
        if (unknownOf[m] >= 0)
        {
          entries.emplace_back(u, unknownOf[m], -1.0);
        }
      }
    }
  }
  const Eigen::Index size = static_cast<Eigen::Index>(this->Direct->Nodes.size());
  Eigen::SparseMatrix<double> matrix(size, size);
  matrix.setFromTriplets(entries.begin(), entries.end());
  this->Direct->Cholesky.compute(matrix);
  if (this->Direct->Cholesky.info() != Eigen::Success)
  {
    return "the coarsest Laplacian of the volume grid could not be factored";
  }
  return "";
}

void vtkFFDGridMultigrid::Cycle(size_t level)
{
  Level& fine = *this->Levels[level];
  if (level + 1 == this->Levels.size())
  {
    const Eigen::Index size = static_cast<Eigen::Index>(this->Direct->Nodes.size());
    Eigen::MatrixXd rhs(size, 3);
    for (Eigen::Index u = 0; u < size; ++u)
    {
      for (int c = 0; c < 3; ++c)
      {
        rhs(u, c) = fine.B[3 * this->Direct->Nodes[u] + c];
      }
    }
    const Eigen::MatrixXd solution = this->Direct->Cholesky.solve(rhs);
    for (Eigen::Index u = 0; u < size; ++u)
    {
      for (int c = 0; c < 3; ++c)
      {
        fine.X[3 * this->Direct->Nodes[u] + c] = solution(u, c);
      }
    }
    return;
  }
  for (const vtkIdType n : fine.Nodes)
  {
    fine.X[3 * n] = fine.X[3 * n + 1] = fine.X[3 * n + 2] = 0.0;
  }
  for (int s = 0; s < Sweeps; ++s)
  {
    fine.Relax(fine.Red);
    fine.Relax(fine.Black);
  }
  fine.Apply(fine.X.data(), fine.R.data());
  for (const vtkIdType n : fine.Nodes)
  {
    for (int c = 0; c < 3; ++c)
    {
      fine.R[3 * n + c] = fine.B[3 * n + c] - fine.R[3 * n + c];
    }
  }
  // Restriction P^T / 2 onto the coarse deep nodes (the fine residual is zero off the deep
  // nodes: R is only ever written there).
  Level& coarse = *this->Levels[level + 1];
  ForEachNode(coarse.Nodes,
    [&](vtkIdType m)
    {
      const vtkIdType i = m % coarse.Dims[0];
      const vtkIdType j = (m / coarse.Dims[0]) % coarse.Dims[1];
      const vtkIdType k = m / coarse.Stride[2];
      const vtkIdType centre = 2 * i + fine.Stride[1] * 2 * j + fine.Stride[2] * 2 * k;
      double sum[3] = { 0.0, 0.0, 0.0 };
      for (int dk = -1; dk <= 1; ++dk)
      {
        for (int dj = -1; dj <= 1; ++dj)
        {
          for (int di = -1; di <= 1; ++di)
          {
            const double w = (di ? 0.5 : 1.0) * (dj ? 0.5 : 1.0) * (dk ? 0.5 : 1.0);
            const double* r =
              &fine.R[3 * (centre + di + fine.Stride[1] * dj + fine.Stride[2] * dk)];
            sum[0] += w * r[0];
            sum[1] += w * r[1];
            sum[2] += w * r[2];
          }
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        coarse.B[3 * m + c] = 0.5 * sum[c];
      }
    });
  this->Cycle(level + 1);
  // Trilinear prolongation of the coarse correction onto the fine deep nodes.
  ForEachNode(fine.Nodes,
    [&](vtkIdType n)
    {
      const vtkIdType index[3] = { n % fine.Dims[0], (n / fine.Dims[0]) % fine.Dims[1],
        n / fine.Stride[2] };
      vtkIdType low[3];
      int count[3];
      for (int a = 0; a < 3; ++a)
      {
        low[a] = index[a] / 2;
        count[a] = index[a] % 2 ? 2 : 1;
      }
      for (int ck = 0; ck < count[2]; ++ck)
      {
        for (int cj = 0; cj < count[1]; ++cj)
        {
          for (int ci = 0; ci < count[0]; ++ci)
          {
            const double w = (count[0] == 2 ? 0.5 : 1.0) * (count[1] == 2 ? 0.5 : 1.0) *
              (count[2] == 2 ? 0.5 : 1.0);
            const double* e = &coarse.X[3 *
              ((low[0] + ci) + coarse.Stride[1] * (low[1] + cj) +
                coarse.Stride[2] * (low[2] + ck))];
            fine.X[3 * n] += w * e[0];
            fine.X[3 * n + 1] += w * e[1];
            fine.X[3 * n + 2] += w * e[2];
          }
        }
      }
    });
  for (int s = 0; s < Sweeps; ++s)
  {
    fine.Relax(fine.Black);
    fine.Relax(fine.Red);
  }
}

int vtkFFDGridMultigrid::Solve(const double* b, double* x, double tolerance, int maxIterations)
{
  Level& top = *this->Levels[0];
  const std::vector<vtkIdType>& nodes = top.Nodes;
  std::fill(x, x + top.X.size(), 0.0);
  std::vector<double> r(b, b + top.X.size()), p(top.X.size(), 0.0), q(top.X.size(), 0.0);
  // Per-field dot products over the deep nodes, in node order (the same sums every run).
  auto dot = [&](const double* u, const double* v, double out[3])
  {
    out[0] = out[1] = out[2] = 0.0;
    for (const vtkIdType n : nodes)
    {
      out[0] += u[3 * n] * v[3 * n];
      out[1] += u[3 * n + 1] * v[3 * n + 1];
      out[2] += u[3 * n + 2] * v[3 * n + 2];
    }
  };
  double limit[3];
  dot(r.data(), r.data(), limit);
  for (double& l : limit)
  {
    l *= tolerance * tolerance;
  }
  auto converged = [&]()
  {
    double rr[3];
    dot(r.data(), r.data(), rr);
    return rr[0] <= limit[0] && rr[1] <= limit[1] && rr[2] <= limit[2];
  };
  if (converged())
  {
    return 0;
  }
  auto precondition = [&]()
  {
    for (const vtkIdType n : nodes)
    {
      std::copy(&r[3 * n], &r[3 * n] + 3, &top.B[3 * n]);
    }
    this->Cycle(0);
  };
  precondition();
  for (const vtkIdType n : nodes)
  {
    std::copy(&top.X[3 * n], &top.X[3 * n] + 3, &p[3 * n]);
  }
  double rz[3];
  dot(r.data(), top.X.data(), rz);
  for (int iteration = 1; iteration <= maxIterations; ++iteration)
  {
    top.Apply(p.data(), q.data());
    double pq[3], alpha[3];
    dot(p.data(), q.data(), pq);
    for (int c = 0; c < 3; ++c)
    {
      alpha[c] = pq[c] > 0.0 ? rz[c] / pq[c] : 0.0;
    }
    for (const vtkIdType n : nodes)
    {
      for (int c = 0; c < 3; ++c)
      {
        x[3 * n + c] += alpha[c] * p[3 * n + c];
        r[3 * n + c] -= alpha[c] * q[3 * n + c];
      }
    }
    if (converged())
    {
      return iteration;
    }
    precondition();
    double next[3], beta[3];
    dot(r.data(), top.X.data(), next);
    for (int c = 0; c < 3; ++c)
    {
      beta[c] = rz[c] > 0.0 ? next[c] / rz[c] : 0.0;
      rz[c] = next[c];
    }
    for (const vtkIdType n : nodes)
    {
      for (int c = 0; c < 3; ++c)
      {
        p[3 * n + c] = top.X[3 * n + c] + beta[c] * p[3 * n + c];
      }
    }
  }
  return -1;
}

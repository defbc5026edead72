// vtkRayMarchReferenceRenderer: one ray. Enter() finds the part of the ray in the kept box
// and lays its segments; then one function per blend marches them (composite, the lab's
// isosurface, VTK's isosurface), sharing the steps below (composite one segment, split it
// at the transfer functions' nodes, find a crossing by bisection, skip empty blocks).
#include "vtkRayMarchReferenceInternals.h"

#include <cstdint>

using namespace raymarch_reference;

namespace
{
/// Where one ray runs and what it has gathered. Points are q(t) = Entry + t Direction in
/// index space, t in model units from the entry point, over [0, Length] cut into Segments
/// equal segments of length H (<= the sample distance).
struct RayState
{
  Vec3 Entry{};
  Vec3 Direction{}; // index units per model unit
  double Length = 0.0;
  std::int64_t Segments = 0;
  double H = 0.0;
  Vec3 Light{};   // unit vector towards the headlight (VTK's L = V = H), once per ray
  double T = 1.0; // transmittance
  double C[3] = { 0.0, 0.0, 0.0 }; // premultiplied colour
  double Samples = 0.0;

  Vec3 At(double t) const
  {
    return { this->Entry[0] + t * this->Direction[0],
      this->Entry[1] + t * this->Direction[1],
      this->Entry[2] + t * this->Direction[2] };
  }
};
}

//------------------------------------------------------------------------------
/// Marches one ray through the prepared scene with one thread's classifier (a nested class
/// of vtkInternals, whose scene it reads).
class vtkRayMarchReferenceRenderer::vtkInternals::RayTracer
{
public:
  RayTracer(const vtkInternals& scene, Classifier& cls)
    : Scene(scene)
    , Cls(cls)
  {
  }

  const RayState& State() const { return this->Ray; }

  /// The kept interval, the segments and the light; false when the ray misses the box.
  bool Enter(const double p0[3], const double p1[3], const double eye[3])
  {
    const vtkInternals& in = this->Scene;
    const Vec3 q0 = TransformPoint(in.WorldToIndex, p0);
    const Vec3 q1 = TransformPoint(in.WorldToIndex, p1);
    const Vec3 dq{ q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2] };

    // The part of [0, 1] inside the box (slab test) and on the kept side of every plane.
    double s0 = 0.0, s1 = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      if (dq[a] == 0.0)
      {
        if (q0[a] < in.Lo[a] || q0[a] > in.Hi[a])
        {
          return false;
        }
        continue;
      }
      double ta = (in.Lo[a] - q0[a]) / dq[a];
      double tb = (in.Hi[a] - q0[a]) / dq[a];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      s0 = std::max(s0, ta);
      s1 = std::min(s1, tb);
    }
    for (const auto& plane : in.PlanesIndex)
    {
      const double value = plane[0] * q0[0] + plane[1] * q0[1] + plane[2] * q0[2] + plane[3];
      const double rate = plane[0] * dq[0] + plane[1] * dq[1] + plane[2] * dq[2];
      if (rate > 0.0)
      {
        s0 = std::max(s0, -value / rate);
      }
      else if (rate < 0.0)
      {
        s1 = std::min(s1, -value / rate);
      }
      else if (value < 0.0)
      {
        return false;
      }
    }
    if (!(s1 > s0))
    {
      return false;
    }
    const double* m = in.IndexToMC;
    const Vec3 dMC{ m[0] * dq[0] + m[1] * dq[1] + m[2] * dq[2],
      m[3] * dq[0] + m[4] * dq[1] + m[5] * dq[2],
      m[6] * dq[0] + m[7] * dq[1] + m[8] * dq[2] };
    const double segmentMC = std::sqrt(Dot(dMC, dMC));
    if (!(segmentMC > 0.0) || !std::isfinite(segmentMC))
    {
      return false;
    }
    RayState& ray = this->Ray;
    ray.Length = (s1 - s0) * segmentMC;
    ray.Entry = { q0[0] + s0 * dq[0], q0[1] + s0 * dq[1], q0[2] + s0 * dq[2] };
    ray.Direction = { dq[0] / segmentMC, dq[1] / segmentMC, dq[2] / segmentMC };
    const double segments = std::max(1.0, std::ceil(ray.Length / in.SampleDistance - 1e-9));
    ray.Segments = static_cast<std::int64_t>(segments);
    ray.H = ray.Length / segments;

    // The headlight, once per ray: from the entry point to the eye (VTK's L = V = H).
    const double entryIndex[3] = { ray.Entry[0], ray.Entry[1], ray.Entry[2] };
    const Vec3 entry = TransformPoint(in.IndexToWorld, entryIndex);
    Vec3 light{ eye[0] - entry[0], eye[1] - entry[1], eye[2] - entry[2] };
    double len = std::sqrt(Dot(light, light));
    if (!(len > 0.0))
    {
      light = { p0[0] - p1[0], p0[1] - p1[1], p0[2] - p1[2] };
      len = std::sqrt(Dot(light, light));
    }
    for (double& c : light)
    {
      c /= len;
    }
    ray.Light = light;

    this->LineDistance =
      in.Blend == vtkVolumeMapper::COMPOSITE_BLEND ? in.LinearScalarSampleDistance : 0.0;
    // Block flags bound the data, not that line between two blocks' samples.
    this->Skipping = in.Skipping && !(this->LineDistance > 0.0);
    this->Split = in.SplitAtNodes && !in.Nodes.empty();
    return true;
  }

  void MarchComposite()
  {
    RayState& ray = this->Ray;
    const double h = ray.H;
    const std::int64_t n = ray.Segments;
    double va = std::numeric_limits<double>::quiet_NaN(); // the scalar at k h, when known
    for (std::int64_t k = 0; k < n;)
    {
      const Vec3 qm = ray.At((k + 0.5) * h);
      if (this->Skipping && this->Scene.BlockSkip[this->Scene.BlockOf(qm)])
      {
        // Every midpoint up to where the ray leaves this block contributes nothing.
        const double j = std::floor(this->Scene.BlockExit(qm, ray.Entry, ray.Direction) / h - 0.5);
        if (j >= static_cast<double>(k))
        {
          k = std::min(static_cast<std::int64_t>(j), n - 1) + 1;
          va = std::numeric_limits<double>::quiet_NaN();
          continue;
        }
      }
      if (this->Split)
      {
        if (std::isnan(va))
        {
          va = this->ScalarAt(k * h);
          ray.Samples += 1;
        }
        const double vb = this->ScalarAt((k + 1) * h);
        ray.Samples += 1;
        this->CompositeSegment(k * h, (k + 1) * h, va, vb);
        va = vb;
      }
      else
      {
        this->Composite((k + 0.5) * h, h);
      }
      if (ray.T < this->Scene.Cutoff)
      {
        break;
      }
      ++k;
    }
  }

  /// The lab's model: composite up to the first point where the density reaches the first iso
  /// value, add the hit coloured by the classification there (white in grayscale), lit
  /// diffusely (N.L; facing the light where the gradient vanishes), and stop (alpha 1).
  void MarchLabIsoSurface(RayResult& out)
  {
    const vtkInternals& in = this->Scene;
    RayState& ray = this->Ray;
    const double h = ray.H;
    const double threshold = in.IsoDensity[0];
    double tHit = -1.0;
    std::int64_t k = 0;
    double va = in.Sample(ray.Entry);
    if (in.Density(va) >= threshold)
    {
      tHit = 0.0;
    }
    ray.Samples += 1;
    while (tHit < 0.0 && k < ray.Segments && ray.T >= in.Cutoff)
    {
      const std::int64_t skipped = this->SkipEndPoints(k);
      if (skipped != k)
      {
        k = skipped;
        va = in.Sample(ray.At(k * h));
        ray.Samples += 1;
        continue;
      }
      const double ta = k * h, tb = (k + 1) * h;
      ray.Samples += 1;
      const double vb = in.Sample(ray.At(tb));
      if (in.Density(vb) >= threshold)
      {
        tHit = this->Bisect(ta, tb, threshold, false);
        if (tHit > ta && this->Split)
        {
          const double vHit = in.Sample(ray.At(tHit));
          ray.Samples += 1;
          this->CompositeSegment(ta, tHit, va, vHit);
        }
        else if (tHit > ta)
        {
          this->Composite(0.5 * (ta + tHit), tHit - ta);
        }
        break;
      }
      if (this->Split)
      {
        this->CompositeSegment(ta, tb, va, vb);
      }
      else
      {
        this->Composite((k + 0.5) * h, h);
      }
      va = vb;
      ++k;
    }
    if (tHit < 0.0)
    {
      return;
    }
    const Vec3 q = ray.At(tHit);
    out.Hit = true;
    out.HitIndex = q;
    double surface[3] = { 1.0, 1.0, 1.0 };
    if (!this->Cls.Grayscale)
    {
      this->Cls.GetColor(in.Range[0] + threshold * (in.Range[1] - in.Range[0]), surface);
    }
    const Vec3 normal = vtkInternals::Normal(in.Gradient(q, ray.Samples));
    const double nDotL = Dot(normal, normal) > 0.0 ? std::max(Dot(normal, ray.Light), 0.0) : 1.0;
    for (int c = 0; c < 3; ++c)
    {
      ray.C[c] += ray.T * surface[c] * nDotL;
    }
    ray.T = 0.0;
  }

  /// VTK's model: every crossing of an iso value composites, front to back, that value's colour
  /// and opacity (lit when Shade is on).
  void MarchVTKIsoSurface(RayResult& out)
  {
    const vtkInternals& in = this->Scene;
    RayState& ray = this->Ray;
    const std::vector<double>& iso = in.IsoDensity;
    double fa = in.Density(in.Sample(ray.Entry));
    ray.Samples += 1;
    for (std::int64_t k = 0; k < ray.Segments && ray.T >= in.Cutoff;)
    {
      const std::int64_t skipped = this->SkipEndPoints(k);
      if (skipped != k)
      {
        k = skipped;
        fa = in.Density(in.Sample(ray.At(k * ray.H)));
        ray.Samples += 1;
        continue;
      }
      const double ta = k * ray.H, tb = (k + 1) * ray.H;
      const double fb = in.Density(in.Sample(ray.At(tb)));
      ray.Samples += 1;
      if (fb != fa)
      {
        const bool rising = fb > fa;
        const int count = static_cast<int>(iso.size());
        for (int c = 0; c < count && ray.T >= in.Cutoff; ++c)
        {
          const int j = rising ? c : count - 1 - c;
          const bool aboveA = fa >= iso[j];
          if (aboveA == (fb >= iso[j]))
          {
            continue;
          }
          const Vec3 q = ray.At(this->Bisect(ta, tb, iso[j], aboveA));
          if (!out.Hit)
          {
            out.Hit = true;
            out.HitIndex = q;
          }
          this->AddIsoCrossing(j, q);
        }
      }
      fa = fb;
      ++k;
    }
  }

private:
  /// The scalar at t: the data's, or with LinearScalarStepInVoxels L (composite blend) the
  /// straight line between the data's values at the multiples of L from the entry (the last at
  /// the ray's end): what pre-integration assumes of a segment between two samples L apart.
  double ScalarAt(double t)
  {
    const double line = this->LineDistance;
    if (!(line > 0.0))
    {
      return this->Scene.Sample(this->Ray.At(t));
    }
    if (!(t >= this->LineT0 && t < this->LineT1))
    {
      this->LineT0 = std::floor(t / line) * line;
      this->LineT1 = std::min(this->LineT0 + line, this->Ray.Length);
      this->LineV0 = this->Scene.Sample(this->Ray.At(this->LineT0));
      this->LineV1 = this->Scene.Sample(this->Ray.At(this->LineT1));
      this->Ray.Samples += 2;
    }
    return this->LineT1 > this->LineT0 ? this->LineV0 +
        (this->LineV1 - this->LineV0) * (t - this->LineT0) / (this->LineT1 - this->LineT0)
                                       : this->LineV0;
  }

  /// Composite one segment of length hs around t = tm: a = 1 - exp(-tau hs), C += T a c,
  /// T -= T a (tau from the opacity per unit distance, vtkInternals::SegmentOpacity).
  void Composite(double tm, double hs)
  {
    RayState& ray = this->Ray;
    const Vec3 qm = ray.At(tm);
    const double v = this->ScalarAt(tm);
    ray.Samples += 1;
    if (!(v == this->LastV))
    {
      this->Cls.Classify(v, this->LastAlpha, this->LastRGB);
      this->LastV = v;
      this->LastH = -1.0;
    }
    if (this->LastAlpha <= 0.0)
    {
      return;
    }
    if (hs != this->LastH)
    {
      this->LastOpacity = this->Scene.SegmentOpacity(this->LastAlpha, hs);
      this->LastH = hs;
    }
    double rgb[3] = { this->LastRGB[0], this->LastRGB[1], this->LastRGB[2] };
    if (this->Scene.Shade)
    {
      this->Scene.ShadeVTK(
        this->LastRGB, vtkInternals::Normal(this->Scene.Gradient(qm, ray.Samples)), ray.Light, rgb);
    }
    const double w = ray.T * this->LastOpacity;
    ray.C[0] += w * rgb[0];
    ray.C[1] += w * rgb[1];
    ray.C[2] += w * rgb[2];
    ray.T -= w;
  }

  /// The t in [ta, tb] where the density crosses s, by bisection; `aboveA`: whether f(ta) >= s.
  double Bisect(double ta, double tb, double s, bool aboveA)
  {
    for (int i = 0; i < this->Scene.Bisections; ++i)
    {
      const double tm = 0.5 * (ta + tb);
      const bool above = this->Scene.Density(this->Scene.Sample(this->Ray.At(tm))) >= s;
      this->Ray.Samples += 1;
      (above == aboveA ? ta : tb) = tm;
    }
    return 0.5 * (ta + tb);
  }

  /// Skip, from the end point t = k h in a block that cannot contribute, to the last end point
  /// still in it; returns the new k (k itself when nothing is skipped).
  std::int64_t SkipEndPoints(std::int64_t k) const
  {
    if (!this->Skipping)
    {
      return k;
    }
    const RayState& ray = this->Ray;
    const Vec3 q = ray.At(k * ray.H);
    if (!this->Scene.BlockSkip[this->Scene.BlockOf(q)])
    {
      return k;
    }
    const double tExit = this->Scene.BlockExit(q, ray.Entry, ray.Direction);
    const double j = std::floor(tExit / ray.H);
    return j > static_cast<double>(k) ? std::min(static_cast<std::int64_t>(j), ray.Segments) : k;
  }

  /// A node of the transfer functions strictly inside [lo, hi]?
  bool NodeBetween(double lo, double hi) const
  {
    const std::vector<double>& nodes = this->Scene.Nodes;
    auto first = std::upper_bound(nodes.begin(), nodes.end(), lo);
    return first != nodes.end() && *first < hi;
  }

  /// Cut [ta, tb] where the scalar (va, vb at the ends) crosses the nodes between va and vb,
  /// each crossing found by bisection, and composite the pieces: a step or a kink of the
  /// functions then falls on a piece's end (second order even for step-like functions).
  void CompositeCut(double ta, double tb, double va, double vb)
  {
    const std::vector<double>& nodes = this->Scene.Nodes;
    const double lo = std::min(va, vb), hi = std::max(va, vb);
    auto first = std::upper_bound(nodes.begin(), nodes.end(), lo);
    auto last = std::lower_bound(first, nodes.end(), hi);
    const bool rising = vb > va;
    const std::ptrdiff_t count = last - first;
    double start = ta;
    for (std::ptrdiff_t i = 0; i < count; ++i)
    {
      const double x = rising ? *(first + i) : *(last - 1 - i);
      double a = start, b = tb;
      for (int it = 0; it < this->Scene.Bisections; ++it)
      {
        const double m = 0.5 * (a + b);
        const double v = this->ScalarAt(m);
        this->Ray.Samples += 1;
        ((v < x) == rising ? a : b) = m;
      }
      const double cut = 0.5 * (a + b);
      if (cut > start)
      {
        this->Composite(0.5 * (start + cut), cut - start);
        start = cut;
      }
    }
    if (tb > start)
    {
      this->Composite(0.5 * (start + tb), tb - start);
    }
  }

  /// A segment whose ends or midpoint show a node of the functions in its scalar range is
  /// halved (down to 1/2^SplitDepth of it) so that a thin band of the functions that the scalar
  /// enters and leaves within the segment is not missed; the pieces are then cut at the
  /// crossings. Segments without a node in range are composited as they are.
  void CompositeSegment(double ta, double tb, double va, double vb, int depth = 0)
  {
    constexpr int SplitDepth = 5;
    const double m = 0.5 * (ta + tb);
    const double vm = this->ScalarAt(m);
    this->Ray.Samples += 1;
    const double lo = std::min({ va, vm, vb }), hi = std::max({ va, vm, vb });
    if (!this->NodeBetween(lo, hi))
    {
      this->Composite(m, tb - ta);
      return;
    }
    if (depth < SplitDepth)
    {
      this->CompositeSegment(ta, m, va, vm, depth + 1);
      this->CompositeSegment(m, tb, vm, vb, depth + 1);
      return;
    }
    this->CompositeCut(ta, m, va, vm);
    this->CompositeCut(m, tb, vm, vb);
  }

  /// Composite the colour and opacity of iso value j at its crossing q (no opacity correction,
  /// as VTK), shaded when the property's Shade is on.
  void AddIsoCrossing(int j, const Vec3& q)
  {
    RayState& ray = this->Ray;
    const double* src = this->Scene.IsoRGBA[j].data();
    double rgb[3] = { src[0], src[1], src[2] };
    if (this->Scene.Shade)
    {
      this->Scene.ShadeVTK(
        src, vtkInternals::Normal(this->Scene.Gradient(q, ray.Samples)), ray.Light, rgb);
    }
    const double w = ray.T * src[3];
    ray.C[0] += w * rgb[0];
    ray.C[1] += w * rgb[1];
    ray.C[2] += w * rgb[2];
    ray.T -= w;
  }

  const vtkInternals& Scene;
  Classifier& Cls;
  RayState Ray;
  bool Split = false;    // cut segments at the transfer functions' nodes
  bool Skipping = false; // leap over blocks that cannot contribute
  // LinearScalarStepInVoxels: the straight line between the data's values at multiples of
  // LineDistance from the entry (0: the data's own scalar), and its current piece.
  double LineDistance = 0.0;
  double LineT0 = 0.0, LineT1 = -1.0, LineV0 = 0.0, LineV1 = 0.0;
  // The last classification and segment opacity, reused while the scalar and length repeat.
  double LastV = std::numeric_limits<double>::quiet_NaN();
  double LastAlpha = 0.0, LastRGB[3] = { 0, 0, 0 }, LastOpacity = 0.0, LastH = -1.0;
};

//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::vtkInternals::Trace(const double p0[3],
  const double p1[3],
  const double eye[3],
  Classifier& cls,
  RayResult& out) const
{
  out = RayResult();
  RayTracer tracer(*this, cls);
  if (!tracer.Enter(p0, p1, eye))
  {
    return;
  }
  if (this->Blend == vtkVolumeMapper::COMPOSITE_BLEND)
  {
    tracer.MarchComposite();
  }
  else if (this->IsoModel == LAB_ISOSURFACE)
  {
    tracer.MarchLabIsoSurface(out);
  }
  else
  {
    tracer.MarchVTKIsoSurface(out);
  }
  const RayState& ray = tracer.State();
  out.Length = ray.Length;
  out.RGBA[0] = ray.C[0];
  out.RGBA[1] = ray.C[1];
  out.RGBA[2] = ray.C[2];
  out.RGBA[3] = 1.0 - ray.T;
  out.Samples = ray.Samples;
}

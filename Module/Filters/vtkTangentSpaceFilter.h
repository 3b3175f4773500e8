/**
 * @class   vtkTangentSpaceFilter
 * @brief   per-vertex tangent and binormal arrays from texture coordinates
 *
 * vtkTangentSpaceFilter computes, for every point of a polygonal mesh with
 * point texture coordinates, an orthonormal tangent frame (T, B, N) in which
 * T follows the +u direction of the texture and B the +v direction. Such a
 * frame is what tangent-space normal mapping needs (see vtkPlanetMapper).
 *
 * Per triangle the 2x2 system of uv differences is solved for T and B
 * (E1 = V1-V0, E2 = V2-V0, det = dU1*dV2 - dV1*dU2,
 * T = (dV2*E1 - dV1*E2)/det, B = (dU1*E2 - dU2*E1)/det), in double precision
 * whatever the input type. The per-triangle T are accumulated on the
 * triangle's vertices (see Weighting), then per vertex
 * T' = normalize(T - (N.T)N) (Gram-Schmidt) and B' = w (N x T'), where the
 * handedness w = sign((N x T').B) is -1 on mirrored texture coordinates.
 * Since sign((N x T).B) = sign(N.(T x B)) = sign(N.(E1 x E2) / det), each
 * triangle's handedness is known without forming B; w is the weighted vote
 * of a vertex's triangles, so B is never summed (and never stored twice).
 *
 * Binormal direction: the seed formula B' = T' x N points along -v when T is
 * along +u and N points outward. This filter stores B' = w (N x T') =
 * -w (T' x N) instead, which points along +v, as OpenGL-convention (+Y up)
 * normal maps expect. On the xy-plane with u = x, v = y and N = +z it gives
 * T = +x, B = +y, w = +1 exactly.
 *
 * Normals: the input point normals are used when present; otherwise
 * area-weighted vertex normals are computed from the faces and added to the
 * output as the NORMALS attribute (named "Normals"), so the output frame is
 * complete. Where an input normal is zero or not finite, the computed one is
 * used for the frame (the input array itself is passed on unchanged).
 *
 * Cells: triangles, polygons (triangulated internally, concave ones too) and
 * triangle strips contribute; the output keeps the input topology. Verts and
 * lines pass through. All point and cell data are passed on. When mirrored
 * vertices are split, the new points are appended and their point data copied.
 *
 * Robustness: a triangle whose uv determinant is zero relative to its uv
 * extent, whose area is zero relative to its edges, or which has a NaN/Inf
 * position, normal or uv contributes nothing. Every output vector is finite and
 * unit length: a vertex left without a tangent (only skipped triangles, pole
 * vertices, T parallel to N, NaN input) takes the mean tangent of its
 * neighbours, projected on its own tangent plane; without usable neighbours it
 * takes a deterministic perpendicular to N. The counts are available from the
 * Get...() methods below. One warning per execution reports them, but only
 * when there is something to act on: NaN/Inf in the input, unusable (zero or
 * non-finite) input normals or points without any normal, points left with
 * only a default perpendicular, or more than a quarter of the triangles
 * skipped. Tangents taken from neighbours alone (the poles of a uv sphere,
 * whose triangles have no uv area) are the expected handling and go to
 * vtkDebugMacro only, as VTK's own filters stay silent there. The tests are
 * scale-free, so coordinates scaled by 1e-30 or 1e+30 give the same frames as
 * at scale 1.
 *
 * Memory: when a buffer cannot be allocated the filter reports its size with
 * an error, leaves the output empty and fails the request (no partial output).
 * The per-point work buffer of a large mesh (from 32 MiB, or 4 MiB in a
 * process's first execution) is mapped, in transparent huge pages where the
 * kernel offers them for madvise (PLANETSHADING_HUGE_PAGES=0 in the
 * environment asks for small pages), and the "Tangents" array is then
 * written over it and cut from it, so it takes no fresh pages; so is the
 * "Binormals" array where a block of its own would be fresh pages too (a
 * process's first execution, or 32 MiB of binormals). Smaller buffers come
 * from malloc, which recycles them between executions; one of 4 MiB or more
 * that malloc maps afresh instead (glibc does while the last output of the
 * same size is still held) is populated in one call, in huge pages where
 * offered, rather than faulted in 4 KiB at a time. The peak is 20-26
 * bytes per triangle on uv spheres of 4M and 17M triangles
 * (docs/benchmarks.md).
 *
 * Choice of the default weighting (docs/benchmarks.md has the error against
 * run time table): on a 1024x512 uv sphere Angle weighting has a mean error of
 * 0.000059 deg against the analytic tangent, 7x less than Uniform and Area
 * (0.00041 deg), and a maximum of 0.0005 deg (0.0028), for 1-7 % more run
 * time than Uniform with the same options (TangentBenchmark). Frames
 * that look right matter more here than the last millisecond, so Angle is the
 * default; Uniform with WeldSeams and SplitMirroredVertices off is the fastest
 * setting.
 *
 * Distributed data: the filter asks upstream for one more level of ghost
 * cells than downstream asks for and sums the ghost triangles too, so that a
 * point on a piece boundary gets the frame of a single-process run; the
 * ghost cells (and the points only they use) are then dropped when
 * downstream asked for none, as VTK's filters do, and points owned by
 * another piece stay marked in the point ghost array. A piece of several
 * without ghost cells is still computed, with one warning (per filter) that
 * its boundary points may differ. An empty piece gives an empty output
 * without an error. The repair counts include the ghost triangles.
 * Threading: the per-triangle and per-vertex work runs through vtkSMPTools;
 * the accumulation happens in a fixed triangle order, so the result is
 * bit-identical whatever the number of threads. Vectors: the triangle frames
 * and the per-point output are computed two or, where the processor has
 * AVX2, four at a time, and with AVX2 a triangle's contribution is added to a
 * point's sums in one vector; each lane does the scalar code's operations in
 * its order (no fused multiply-add), so the result is bit-identical to it.
 *
 * @sa vtkPolyDataTangents vtkPolyDataNormals vtkPlanetMapper
 */

#ifndef vtkTangentSpaceFilter_h
#define vtkTangentSpaceFilter_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkTangentSpaceFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkTangentSpaceFilter* New();
  vtkTypeMacro(vtkTangentSpaceFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the per-triangle tangents are summed on a vertex.
  enum WeightingModes
  {
    /// The seed's plain sum of the unnormalised per-triangle T.
    UNIFORM = 0,
    /// Unit T weighted by the triangle's area.
    AREA = 1,
    /// Unit T weighted by the triangle's angle at the vertex.
    ANGLE = 2
  };

  ///@{
  /**
   * How triangle contributions are weighted on a vertex (default ANGLE).
   */
  vtkSetClampMacro(Weighting, int, UNIFORM, ANGLE);
  vtkGetMacro(Weighting, int);
  void SetWeightingToUniform() { this->SetWeighting(UNIFORM); }
  void SetWeightingToArea() { this->SetWeighting(AREA); }
  void SetWeightingToAngle() { this->SetWeighting(ANGLE); }
  ///@}

  ///@{
  /**
   * Split a vertex whose triangles disagree on handedness (mirrored uv) into
   * one point per side, so that the mirrored halves do not cancel. New points
   * are appended and the point data copied to them. Default on.
   */
  vtkSetMacro(SplitMirroredVertices, bool);
  vtkGetMacro(SplitMirroredVertices, bool);
  vtkBooleanMacro(SplitMirroredVertices, bool);
  ///@}

  ///@{
  /**
   * Give points that share a position and a normal (within 30 degrees) but
   * carry different texture coordinates, such as the seam column of a uv
   * sphere, one tangent frame when their handedness agrees and their own
   * tangents agree within 45 degrees (so the parameter singularity at a pole is
   * not welded). Default on. A seam's points lie on the mesh's boundary
   * (edges of one triangle, on either side of the cut), so only boundary
   * points, and points no usable triangle reaches, are searched: two closed
   * surfaces that touch at a vertex are not welded there.
   */
  vtkSetMacro(WeldSeams, bool);
  vtkGetMacro(WeldSeams, bool);
  vtkBooleanMacro(WeldSeams, bool);
  ///@}

  ///@{
  /**
   * Cut periodic seams (default on): a sphere mapped by longitude
   * (vtkTextureMapToSphere with PreventSeam off, icospheres, planet models)
   * has a column of polygons whose u runs from about 1 back to about 0; they
   * would sweep the whole texture backwards and look mirrored. A polygon that
   * spans more than half the texture in u and is oriented in uv against the
   * mesh's majority, and that shifting its low corners by one period turns
   * right, gets copies of those corners with u + 1 (point data copied), so the
   * texture and the frames are continuous and WeldSeams gives both sides one
   * frame. A polygon that really spans the texture (a plane's single quad)
   * keeps its orientation and is left alone; real mirroring (PreventSeam on)
   * is split as before. Also, a pole point (v = 0 or 1) shared by several
   * polygons gets one copy per polygon at the polygon's mid-longitude u, so
   * the texture does not pinch into a fan. Triangle strips are not cut (a
   * warning counts those that cross a seam). CutPeriodicSeamsInV does the
   * same in v (default off). On a mesh of triangles the frames' own pass
   * looks for such polygons and poles, so a mesh with none pays next to
   * nothing; one with some is cut when they are found and its frames are
   * computed on the cut mesh (up to one pass more than cutting first).
   */
  vtkSetMacro(CutPeriodicSeams, bool);
  vtkGetMacro(CutPeriodicSeams, bool);
  vtkBooleanMacro(CutPeriodicSeams, bool);
  vtkSetMacro(CutPeriodicSeamsInV, bool);
  vtkGetMacro(CutPeriodicSeamsInV, bool);
  vtkBooleanMacro(CutPeriodicSeamsInV, bool);
  ///@}

  ///@{
  /**
   * Emit 4-component tangents (xyz + handedness w = +/-1, glTF style) instead
   * of 3 components. VTK 9.1's own normal mapping reads only 3-component
   * float tangents, and vtkDataSetAttributes takes only 3-component arrays as
   * the TANGENTS attribute: 4-component tangents are added as the plain point
   * array "Tangents". Default off.
   */
  vtkSetMacro(TangentsWithHandedness, bool);
  vtkGetMacro(TangentsWithHandedness, bool);
  vtkBooleanMacro(TangentsWithHandedness, bool);
  ///@}

  ///@{
  /**
   * Emit the "Binormals" array. A shader that reconstructs B = w (N x T)
   * from 4-component tangents does not need it. Default on.
   */
  vtkSetMacro(ComputeBinormals, bool);
  vtkGetMacro(ComputeBinormals, bool);
  vtkBooleanMacro(ComputeBinormals, bool);
  ///@}

  ///@{
  /**
   * What the last execution found (reset on every execution).
   * - skipped triangles: no usable uv (det = 0 relative to the uv extent), zero
   *   area, or NaN/Inf in a position, normal or uv (the last also counted alone);
   * - repaired points: tangent taken from neighbours, or a default
   *   perpendicular to N; normals replaced where the input normal was unusable;
   * - split points: points added by SplitMirroredVertices;
   * - welded points: points whose frame was shared across a seam.
   */
  vtkGetMacro(NumberOfSkippedTriangles, vtkIdType);
  vtkGetMacro(NumberOfNonFiniteTriangles, vtkIdType);
  vtkGetMacro(NumberOfPointsRepairedFromNeighbors, vtkIdType);
  vtkGetMacro(NumberOfPointsWithDefaultTangent, vtkIdType);
  vtkGetMacro(NumberOfRepairedNormals, vtkIdType);
  vtkGetMacro(NumberOfSplitPoints, vtkIdType);
  vtkGetMacro(NumberOfWeldedPoints, vtkIdType);
  /// Polygons that crossed a periodic seam, points added to cut the seams,
  /// and points added at shared poles (see CutPeriodicSeams).
  vtkGetMacro(NumberOfSeamCells, vtkIdType);
  vtkGetMacro(NumberOfSeamPoints, vtkIdType);
  vtkGetMacro(NumberOfPolePoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Add the counts above to the output's field data, one single-value
   * vtkIdTypeArray each, named "TangentSpace" + the count's name
   * ("TangentSpaceSkippedTriangles", ...), so they travel with the data (and
   * show in ParaView's Information panel). Default off.
   */
  vtkSetMacro(RepairCountsInFieldData, bool);
  vtkGetMacro(RepairCountsInFieldData, bool);
  vtkBooleanMacro(RepairCountsInFieldData, bool);
  ///@}

protected:
  vtkTangentSpaceFilter();
  ~vtkTangentSpaceFilter() override = default;

  /// Asks upstream for one level of ghost cells more than downstream asks for.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Seams, then the frames (ComputeOutput); errors and an empty output on bad input.
  int ComputePiece(vtkPolyData* input, vtkPolyData* output);
  /**
   * Drops the ghost cells (and the points only they use) when downstream
   * asked for none; warns once when a piece of several has no ghost cells.
   */
  void FinishPiece(vtkPolyData* input, vtkPolyData* output, int pieces, int ghostLevels);
  void AddRepairCounts(vtkPolyData* output) const;
  /// The input with its periodic seams cut (PlanetSeamCutter.h), counted.
  vtkSmartPointer<vtkPolyData> CutSeams(vtkPolyData* input);
  /// ComputeOutput's result when `checkSeams` found seams that may need
  /// cutting: the output is untouched.
  static constexpr int SEAMS_TO_CUT = 2;
  /**
   * The work of RequestData on validated input (throws std::bad_alloc): 1 on
   * success, 0 on error, or SEAMS_TO_CUT when `checkSeams` (the seams are
   * not cut yet) and the sums found a triangle that wraps or a shared pole.
   * `checkSeams` is only asked for a mesh of triangles in 64-bit ids
   * (TriangleList::IsInputConnectivity).
   */
  int ComputeOutput(vtkPolyData* input, vtkPolyData* output, vtkDataArray* tcoords,
                    vtkDataArray* inNormals, bool checkSeams);
  /// Counts every repair of the last execution: a warning when actionable.
  void ReportRepairs(vtkIdType numPoints, vtkIdType numTriangles);

  int Weighting = ANGLE;
  bool SplitMirroredVertices = true;
  bool WeldSeams = true;
  bool TangentsWithHandedness = false;
  bool ComputeBinormals = true;
  bool CutPeriodicSeams = true;
  bool CutPeriodicSeamsInV = false;
  bool RepairCountsInFieldData = false;
  bool ReportedMissingGhostCells = false;

  vtkIdType NumberOfSkippedTriangles = 0;
  vtkIdType NumberOfNonFiniteTriangles = 0;
  vtkIdType NumberOfPointsRepairedFromNeighbors = 0;
  vtkIdType NumberOfPointsWithDefaultTangent = 0;
  vtkIdType NumberOfRepairedNormals = 0;
  vtkIdType NumberOfSplitPoints = 0;
  vtkIdType NumberOfWeldedPoints = 0;
  vtkIdType NumberOfSeamCells = 0;
  vtkIdType NumberOfSeamPoints = 0;
  vtkIdType NumberOfPolePoints = 0;

private:
  vtkTangentSpaceFilter(const vtkTangentSpaceFilter&) = delete;
  void operator=(const vtkTangentSpaceFilter&) = delete;
};

#endif

<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CrossVolTetGenMesher" class="vtkCrossVolTetGenMesher" label="CrossVol TetGen Mesher">
      <Documentation short_help="TetGen meshing; anchors become mesh vertices.">
        Tetrahedralizes a closed surface with TetGen. Surface anchors become surface vertices at exactly their
        position, interior anchors interior vertices. Output: a CrossVol model grid (AnchorId, DomainId).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The closed surface.</Documentation>
      </InputProperty>
      <InputProperty name="Anchors" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>Anchors: points with point data AnchorId (optional).</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <IdTypeVectorProperty name="TargetNumberOfTets" command="SetTargetNumberOfTets" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Aim at about this many tets (0: use MaximumVolume).</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="MaximumVolume" command="SetMaximumVolume" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest tet volume (0: no bound).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius-edge ratio quality bound (0: none).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveSurface" command="SetPreserveSurface" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the surface triangles (no Steiner points on the boundary).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SurfaceTolerance" command="SetSurfaceTolerance" number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Distance (relative to the bounding-box diagonal) within which an anchor is on the surface.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>

    <SourceProxy name="CrossVolAnchorAttacher" class="vtkCrossVolAnchorAttacher" label="CrossVol Attach Anchors">
      <Documentation short_help="Makes anchors vertices of an existing tet mesh.">
        Snaps each anchor to a vertex within the tolerance, or inserts it by splitting the containing tet, face or edge.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The tetrahedral mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Anchors" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>Anchors: points with point data AnchorId.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SnapTolerance" command="SetSnapTolerance" number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Snap distance relative to the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>

    <SourceProxy name="CrossVolDecompositionValidator" class="vtkCrossVolDecompositionValidator" label="CrossVol Validate Decomposition">
      <Documentation short_help="Checks a decomposed model against its template.">
        Runs the decomposition oracle; the output carries field data Violations and NumberOfViolations.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The model grid.</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The template grid.</Documentation>
      </InputProperty>
      <IntVectorProperty name="BoundaryOnly" command="SetBoundaryOnly" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Check only the boundary decomposition.</Documentation>
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="CrossVolTemplateBuilder" class="vtkCrossVolTemplateBuilder" label="CrossVol Template Builder">
      <Documentation short_help="Builds the template (base domains) from a base model.">
        Links the surface anchors by non-crossing surface paths into a layout of triangular patches, straightens
        it and tetrahedralizes it with TetGen on the anchors only. With a Template input, only verifies that
        template against the model and passes it through. Output: the template grid (AnchorId, DomainId).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The base model grid with its anchors.</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>A user template to verify and pass through (optional).</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
    </SourceProxy>

    <SourceProxy name="CrossVolPatchDecomposition" class="vtkCrossVolPatchDecomposition" label="CrossVol Patch Decomposition">
      <Documentation short_help="Boundary curves and patches consistent with the template.">
        Traces every boundary edge of the template as a path of surface edges and labels every boundary triangle
        with its patch (DomainId). Field data NumberOfSplits counts the refinements made for the paths.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The model grid with anchors matching the template's.</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The template grid.</Documentation>
      </InputProperty>
    </SourceProxy>

    <SourceProxy name="CrossVolCurveTracer" class="vtkCrossVolCurveTracer" label="CrossVol Curve Tracer">
      <Documentation short_help="Interior curves of the template through the solid.">
        Traces every interior edge of the template that has no curve yet as a shortest path of mesh edges through
        the solid (DomainId = template edge id), avoiding the boundary surface and every existing curve and patch.
        Faces are split where a path needs a virtual edge; field data NumberOfSplits counts them.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The model grid with its boundary decomposed (CrossVol Patch Decomposition).</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The template grid.</Documentation>
      </InputProperty>
    </SourceProxy>

    <SourceProxy name="CrossVolPeeler" class="vtkCrossVolPeeler" label="CrossVol Peeler">
      <Documentation short_help="Interior curves, interior patches and C-polys: the volumetric decomposition.">
        The advancing front from the boundary patches inward: cell by cell, traces the cell's interior edges that
        have no curve yet, builds every interior patch by growing a region around its loop and peeling it (DomainId =
        template face id), and labels every tet with its C-poly (DomainId = template cell id). Field data:
        NumberOfSplits (points added), NumberOfCurves, NumberOfPatches, CurveSeconds, PatchSeconds, LabelSeconds,
        CurvesTracedFirst (1 when the paper's cell-by-cell curve order failed and every curve was traced first), FailedOrderSeconds,
        CoarseningGrowthUsed, TetsBeforeCoarsening, NumberOfCollapses, CoarsenSeconds, CoarseningsBetweenPatches,
        PatchesRebuiltForAnchors (a cell's last patch rebuilt so that the cell encloses no anchor but its corners),
        CurvesMoved (curves taken out of a patch's way and traced again around it), PatchesTakenOut (built patches
        taken out of a later patch's way and built again after it, in a last attempt).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The model grid with its boundary decomposed (CrossVol Patch Decomposition, optionally followed by CrossVol Curve Tracer).</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The template grid.</Documentation>
      </InputProperty>
      <IntVectorProperty name="CoarsenFreeVertices" command="SetCoarsenFreeVertices" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Once every C-poly is labelled, collapse the short edges at free and patch-interior points the construction added (never an input point, a curve point or an anchor; a patch keeps its template face): fewer and fatter tets next to the patches, which the MVC warp folds less.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CoarseningGrowth" command="SetCoarseningGrowth" number_of_elements="1" default_values="1.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>With CoarsenFreeVertices, coarsen between patches too whenever the construction's refinements have taken the mesh over this many times the tets it had at the last coarsening, so that later patches are built on the smaller mesh. 0: only once every C-poly is labelled.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
    <SourceProxy name="CrossVolStretcher" class="vtkCrossVolStretcher" label="CrossVol Stretcher">
      <Documentation short_help="Straightens interior curves and smooths interior patches of a decomposed model.">
        Paper section 4: curve vertices move by eq. 2, patch vertices by eq. 3, free vertices within three rings
        by the relaxed uniform Laplacian; surface vertices and anchors never move, and a move that would make a
        tet non-positive is refused. Field data: StretchSweeps, StretchMoves, StretchRefused.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The model decomposed into C-polys (CrossVol Peeler).</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The template grid.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Relaxation factor of eq. 2 and 3.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSweeps" command="SetMaximumSweeps" number_of_elements="1" default_values="1000">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Upper bound on the sweeps (they stop earlier once the moves are trivial).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="1e-4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>A sweep whose largest move is below this fraction of the bounding-box diagonal ends the sweeps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShapeFloor" command="SetShapeFloor" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Shape guard: a move may not leave a tet around the vertex with a shape (1 regular, 0 flat) below the smaller of its shape before and this floor. 0 refuses only inverted tets.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
    <SourceProxy name="CrossVolWarpQuality" class="vtkCrossVolWarpQuality" label="CrossVol Warp Quality">
      <Documentation short_help="Scores a warp against its source: exact inversions and L2 stretch per tet.">
        Input: a grid whose points are warped positions, with the source positions in a point-data array
        (SourcePosition, as CrossVol MVC Warp writes it). Output: cell data Inverted and L2Stretch (both solids at
        equal volume); field data InvertedTets, InvertedFraction, L2StretchMean, L2StretchMax.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The warped grid.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SourcePositionArray" command="SetSourcePositionArray" number_of_elements="1" default_values="SourcePosition">
        <Documentation>Point-data array with the source positions (3 components).</Documentation>
      </StringVectorProperty>
    </SourceProxy>
    <SourceProxy name="CrossVolMVCWarp" class="vtkCrossVolMVCWarp" label="CrossVol MVC Warp">
      <Documentation short_help="Warps a decomposed source model into a decomposed target through their template.">
        Maps each model onto the template (skeleton by arc length and mean-value patch maps, C-poly interiors by
        3D mean value coordinates), untangles each domain image (local max-min-volume sweeps with the curve and patch points sliding on the template, then Garanzha et al. 2021; optional), locates every
        source point in the target's domain image within its C-poly and maps it back with barycentric coordinates,
        then untangles the composed warp with the boundary and the anchors fixed (optional).
        Output: the source grid with warped points, point data SourcePosition, cell data Inverted and L2Stretch;
        field data InvertedTets (final), InvertedTetsBefore (the composed warp's), WarpUntangleSeconds, AnchorError, BoundaryFit, UnlocatedPoints, SourceDomainInvertedBefore,
        TargetDomainInvertedBefore, SourceDomainInverted and TargetDomainInverted (after untangling),
        UntangleSeconds, L2StretchMean, L2StretchMax, MapSeconds.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The source model, decomposed into C-polys (CrossVol Peeler).</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The target model, decomposed against the same template.</Documentation>
      </InputProperty>
      <InputProperty name="Template" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The template grid.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LocationTolerance" command="SetLocationTolerance" number_of_elements="1" default_values="1e-9">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>How far outside a domain-image tet (barycentric) a point may lie and still be located in it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Untangle" command="SetUntangle" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Untangle each domain image with inverted tets before locating: local max-min-volume sweeps (Freitag and Plassmann 2000) with the curve and patch points sliding on their template edge or face and the anchors fixed (with GlobalUntangling, then Garanzha et al. 2021 on what they leave).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UntangleWarp" command="SetUntangleWarp" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Untangle the composed warp when it has inverted tets (the source tets as reference shapes), with every source boundary point and every anchor fixed: the last step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GlobalUntangling" command="SetGlobalUntangling" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Untangle with Garanzha et al. 2021 around every fold of the composed warp (and on what the sweeps leave in the domain images) instead of local sweeps, Garanzha's regions for what they leave and local shape improvement: lower stretch, but minutes to hours on 100k+ tets.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumUntanglingRegions" command="SetMaximumUntanglingRegions" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>At most this many of Garanzha's regions (4, 8, 16 rings around the folds) while untangling the composed warp; 0: none (the local method stops after its sweeps; with GlobalUntangling the composed warp then stays as it is). Each costs more than the one before: minutes on 1M tets.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShapeSweeps" command="SetShapeSweeps" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>At most this many sweeps of the local shape pass once the warp's folds are gone (0: none): lower stretch for time; on large meshes it is the largest part of the map.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlideSurface" command="SetSlideSurface" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>While untangling the warp, let the local sweeps slide the source's boundary points (not the anchors) on the target surface: the boundary fit stays, and the folds under the surface get room. Off (or with FixSkeleton) the boundary stays where the composed warp put it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FixSkeleton" command="SetFixSkeleton" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>While untangling the warp, keep the interior curves and patches fixed too: the C-poly correspondence stays exact, but the untangler has less room (slower, higher stretch).</Documentation>
      </IntVectorProperty>
    </SourceProxy>
    <SourceProxy name="CrossVolStructureTransfer" class="vtkCrossVolStructureTransfer" label="CrossVol Structure Transfer">
      <Documentation short_help="Carries a structure embedded in the source solid (a surface, curves, points) into the target through a warp.">
        Each structure point is located in the source tets of the warp (their SourcePosition coordinates) and mapped
        with its barycentric coordinates onto the tet's warped positions. The output has the structure's type,
        cells and attributes, with point data SourcePosition and Located (0 for points in no source tet) and field
        data UnlocatedPoints. Points outside the source solid raise an error (they keep their positions) or, with
        OutsidePolicy ClampToNearestTet, are mapped from the closest point of the nearest tet.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The structure, in source coordinates (any point set: polydata, unstructured grid, ...).</Documentation>
      </InputProperty>
      <InputProperty name="Warp" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The warp: the output of CrossVol MVC Warp (warped points, point data SourcePosition).</Documentation>
      </InputProperty>
      <IntVectorProperty name="OutsidePolicy" command="SetOutsidePolicy" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Error on outside"/>
          <Entry value="1" text="Clamp to nearest tet"/>
        </EnumerationDomain>
        <Documentation>What happens to points in no source tet: an error (they keep their positions), or the closest point of the nearest tet is mapped.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LocationTolerance" command="SetLocationTolerance" number_of_elements="1" default_values="1e-9">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>How far outside a source tet (barycentric) a point may lie and still be located in it.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
    <SourceProxy name="CrossVolThinPlateSplineWarp" class="vtkCrossVolThinPlateSplineWarp" label="CrossVol Thin Plate Spline Warp">
      <Documentation short_help="Warps a source model into a target by the thin-plate spline through their anchors (the baseline).">
        vtkThinPlateSplineTransform with the R basis on the anchor pairs matched by AnchorId. It interpolates the
        anchors but ignores the target's boundary. Output: the source grid with warped points, point data
        SourcePosition, cell data Inverted and L2Stretch; field data InvertedTets, AnchorError, BoundaryFit,
        OutsideShare (share of warped points outside the target solid), L2StretchMean, L2StretchMax, Landmarks,
        MapSeconds.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The source model (tets with AnchorId).</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The target model, with anchors of the same ids.</Documentation>
      </InputProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

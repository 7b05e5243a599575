#include "placement.H"
#include "polyMesh.H"
#include "cyclicPolyPatch.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::placementBox::placementBox(const polyMesh& mesh)
:
    bounds(mesh.bounds()),
    length(bounds.span()),
    periodic(3, false)
{
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<cyclicPolyPatch>(pp) && pp.size())
        {
            const vector n = cmptMag(mesh.faceAreas()[pp.start()]);
            periodic[findMax(n)] = true;
        }
    }
}


Foam::scalar Foam::placementBox::longestSide() const
{
    return cmptMax(length);
}


Foam::scalar Foam::siteLattice::hollowHeight() const
{
    const scalar h2 = sqr(distance) - 0.25*(sqr(sb) + sqr(sc));
    return h2 > 0 ? std::sqrt(h2) : 0;
}


Foam::List<Foam::vector> Foam::siteLattice::layerSites
(
    const boundBox& bounds,
    scalar height,
    label parity
) const
{
    List<vector> sites(nb*nc);
    label k = 0;
    // Even layers at lo + (i + 1/2) s, odd ones half a spacing over, at
    // lo + i s: both inside [lo, hi) of the period
    const scalar shift = (parity % 2) ? 0.0 : 0.5;
    for (label i = 0; i < nb; ++i)
    {
        for (label j = 0; j < nc; ++j)
        {
            vector p;
            p[axis] = height;
            p[b] = bounds.min()[b] + (i + shift)*sb;
            p[c] = bounds.min()[c] + (j + shift)*sc;
            sites[k++] = p;
        }
    }
    return sites;
}

// ************************************************************************* //

#pragma once
// The tolerances of the specimen generator, in one place. Each is relative to the lattice cell
// size a (the nominal particle size), so that a specimen and its scaled copy are cut alike.
namespace polycrack::specimen_tolerance {

// Two vertices of a cell closer than this * a are one vertex, and a vertex closer than this * a
// to the chord of its two neighbours is dropped (collinear, or reflex by round-off). Clipping
// round-off is ~1e-16 of the coordinates; a genuine Voronoi vertex this close to a chord occurs
// with probability ~1e-12 per vertex. Dropping such a vertex moves the boundary by at most
// this * a, so the area bookkeeping stays exact to ~1e-12 a^2 per particle. Never below 64 ulps
// of the coordinates (trim.cpp), for a specimen placed far from the origin.
inline constexpr double kVertex = 1e-12;

// A trimmed piece whose area is at most this * a^2 is a round-off sliver (a cell that touches an
// outline piece along an edge or at a vertex) and is dropped.
inline constexpr double kZeroArea = 1e-12;

// Two pieces of one cell are merged when the area of the convex hull of their union exceeds the
// sum of their areas by at most this fraction: their union is convex up to round-off.
inline constexpr double kConvexUnion = 1e-12;

// Two edges lie on one line when the end points of one are within this * a of the line of the
// other. Both sides of a tessellation edge are cut by the same line (the same bisector or
// outline diagonal, evaluated bit-identically from both cells), so they agree to round-off.
inline constexpr double kCollinearEdge = 1e-9;

// A pair of particles is bonded when their common boundary is longer than this * a. Shorter
// common edges are the stubs of nearly co-circular point quadruples (length ~ xi * a in a nearly
// regular lattice); a bar through them would have a stiffness 1e-6 of a normal one.
inline constexpr double kBondEdge = 1e-6;

}  // namespace polycrack::specimen_tolerance

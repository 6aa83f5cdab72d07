#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 1
#define WP_NO_CRT
#include "builtin.h"
#include "deterministic.h"

#define builtin_tid1d() wp::linear_tid<wp_linear_tid>(task_index, dim)
#define builtin_tid2d(x, y) wp::tid(x, y, task_index, dim)
#define builtin_tid3d(x, y, z) wp::tid(x, y, z, task_index, dim)
#define builtin_tid4d(x, y, z, w) wp::tid(x, y, z, w, task_index, dim)

#define builtin_block_dim() wp::block_dim()


// avoid namespacing of float type for casting to float type, this is to avoid wp::float(x), which is not valid in C++
#define float(x) cast_float(x)
#define adj_float(x, adj_x, adj_ret) adj_cast_float(x, adj_x, adj_ret)

#define int(x) cast_int(x)
#define adj_int(x, adj_x, adj_ret) adj_cast_int(x, adj_x, adj_ret)


struct Geom_4022bfa7
{
    wp::vec_t<3, wp::float32> pos;
    wp::mat_t<3, 3, wp::float32> rot;
    wp::vec_t<3, wp::float32> normal;
    wp::vec_t<3, wp::float32> size;
    wp::float32 margin;
    wp::mat_t<6, 3, wp::float32> polyvert;
    wp::int32 vertadr;
    wp::int32 vertnum;
    wp::array_t<wp::vec_t<3, wp::float32>> vert;
    wp::int32 graphadr;
    wp::array_t<wp::int32> graph;
    wp::int32 mesh_polynum;
    wp::int32 mesh_polyadr;
    wp::array_t<wp::vec_t<3, wp::float32>> mesh_polynormal;
    wp::array_t<wp::int32> mesh_polyvertadr;
    wp::array_t<wp::int32> mesh_polyvertnum;
    wp::array_t<wp::int32> mesh_polyvert;
    wp::array_t<wp::int32> mesh_polymapadr;
    wp::array_t<wp::int32> mesh_polymapnum;
    wp::array_t<wp::int32> mesh_polymap;
    wp::int32 index;


    Geom_4022bfa7() = default;
    CUDA_CALLABLE Geom_4022bfa7(wp::vec_t<3, wp::float32> const& pos,
    wp::mat_t<3, 3, wp::float32> const& rot = {},
    wp::vec_t<3, wp::float32> const& normal = {},
    wp::vec_t<3, wp::float32> const& size = {},
    wp::float32 const& margin = {},
    wp::mat_t<6, 3, wp::float32> const& polyvert = {},
    wp::int32 const& vertadr = {},
    wp::int32 const& vertnum = {},
    wp::array_t<wp::vec_t<3, wp::float32>> const& vert = {},
    wp::int32 const& graphadr = {},
    wp::array_t<wp::int32> const& graph = {},
    wp::int32 const& mesh_polynum = {},
    wp::int32 const& mesh_polyadr = {},
    wp::array_t<wp::vec_t<3, wp::float32>> const& mesh_polynormal = {},
    wp::array_t<wp::int32> const& mesh_polyvertadr = {},
    wp::array_t<wp::int32> const& mesh_polyvertnum = {},
    wp::array_t<wp::int32> const& mesh_polyvert = {},
    wp::array_t<wp::int32> const& mesh_polymapadr = {},
    wp::array_t<wp::int32> const& mesh_polymapnum = {},
    wp::array_t<wp::int32> const& mesh_polymap = {},
    wp::int32 const& index = {})
        : pos{pos}
        , rot{rot}
        , normal{normal}
        , size{size}
        , margin{margin}
        , polyvert{polyvert}
        , vertadr{vertadr}
        , vertnum{vertnum}
        , vert{vert}
        , graphadr{graphadr}
        , graph{graph}
        , mesh_polynum{mesh_polynum}
        , mesh_polyadr{mesh_polyadr}
        , mesh_polynormal{mesh_polynormal}
        , mesh_polyvertadr{mesh_polyvertadr}
        , mesh_polyvertnum{mesh_polyvertnum}
        , mesh_polyvert{mesh_polyvert}
        , mesh_polymapadr{mesh_polymapadr}
        , mesh_polymapnum{mesh_polymapnum}
        , mesh_polymap{mesh_polymap}
        , index{index}

    {
    }

    CUDA_CALLABLE Geom_4022bfa7& operator += (const Geom_4022bfa7& rhs)
    {    pos += rhs.pos;
    rot += rhs.rot;
    normal += rhs.normal;
    size += rhs.size;
    margin += rhs.margin;
    polyvert += rhs.polyvert;
    vertadr += rhs.vertadr;
    vertnum += rhs.vertnum;
    graphadr += rhs.graphadr;
    mesh_polynum += rhs.mesh_polynum;
    mesh_polyadr += rhs.mesh_polyadr;
    index += rhs.index;

        return *this;}

};

static CUDA_CALLABLE void adj_Geom_4022bfa7(wp::vec_t<3, wp::float32> const&,
    wp::mat_t<3, 3, wp::float32> const&,
    wp::vec_t<3, wp::float32> const&,
    wp::vec_t<3, wp::float32> const&,
    wp::float32 const&,
    wp::mat_t<6, 3, wp::float32> const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::array_t<wp::vec_t<3, wp::float32>> const&,
    wp::int32 const&,
    wp::array_t<wp::int32> const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::array_t<wp::vec_t<3, wp::float32>> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::int32> const&,
    wp::int32 const&,
    wp::vec_t<3, wp::float32> & adj_pos,
    wp::mat_t<3, 3, wp::float32> & adj_rot,
    wp::vec_t<3, wp::float32> & adj_normal,
    wp::vec_t<3, wp::float32> & adj_size,
    wp::float32 & adj_margin,
    wp::mat_t<6, 3, wp::float32> & adj_polyvert,
    wp::int32 & adj_vertadr,
    wp::int32 & adj_vertnum,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_vert,
    wp::int32 & adj_graphadr,
    wp::array_t<wp::int32> & adj_graph,
    wp::int32 & adj_mesh_polynum,
    wp::int32 & adj_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_mesh_polynormal,
    wp::array_t<wp::int32> & adj_mesh_polyvertadr,
    wp::array_t<wp::int32> & adj_mesh_polyvertnum,
    wp::array_t<wp::int32> & adj_mesh_polyvert,
    wp::array_t<wp::int32> & adj_mesh_polymapadr,
    wp::array_t<wp::int32> & adj_mesh_polymapnum,
    wp::array_t<wp::int32> & adj_mesh_polymap,
    wp::int32 & adj_index,
    Geom_4022bfa7 & adj_ret)
{
    adj_pos += adj_ret.pos;
    adj_rot += adj_ret.rot;
    adj_normal += adj_ret.normal;
    adj_size += adj_ret.size;
    adj_margin += adj_ret.margin;
    adj_polyvert += adj_ret.polyvert;
    adj_vertadr += adj_ret.vertadr;
    adj_vertnum += adj_ret.vertnum;
    adj_vert = adj_ret.vert;
    adj_graphadr += adj_ret.graphadr;
    adj_graph = adj_ret.graph;
    adj_mesh_polynum += adj_ret.mesh_polynum;
    adj_mesh_polyadr += adj_ret.mesh_polyadr;
    adj_mesh_polynormal = adj_ret.mesh_polynormal;
    adj_mesh_polyvertadr = adj_ret.mesh_polyvertadr;
    adj_mesh_polyvertnum = adj_ret.mesh_polyvertnum;
    adj_mesh_polyvert = adj_ret.mesh_polyvert;
    adj_mesh_polymapadr = adj_ret.mesh_polymapadr;
    adj_mesh_polymapnum = adj_ret.mesh_polymapnum;
    adj_mesh_polymap = adj_ret.mesh_polymap;
    adj_index += adj_ret.index;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE Geom_4022bfa7 add(const Geom_4022bfa7& a, const Geom_4022bfa7& b)
{
    return Geom_4022bfa7();
}

static CUDA_CALLABLE void adj_atomic_add(Geom_4022bfa7* p, Geom_4022bfa7 t)
{
    wp::adj_atomic_add(&p->pos, t.pos);
    wp::adj_atomic_add(&p->rot, t.rot);
    wp::adj_atomic_add(&p->normal, t.normal);
    wp::adj_atomic_add(&p->size, t.size);
    wp::adj_atomic_add(&p->margin, t.margin);
    wp::adj_atomic_add(&p->polyvert, t.polyvert);
    wp::adj_atomic_add(&p->vertadr, t.vertadr);
    wp::adj_atomic_add(&p->vertnum, t.vertnum);
    wp::adj_atomic_add(&p->vert, t.vert);
    wp::adj_atomic_add(&p->graphadr, t.graphadr);
    wp::adj_atomic_add(&p->graph, t.graph);
    wp::adj_atomic_add(&p->mesh_polynum, t.mesh_polynum);
    wp::adj_atomic_add(&p->mesh_polyadr, t.mesh_polyadr);
    wp::adj_atomic_add(&p->mesh_polynormal, t.mesh_polynormal);
    wp::adj_atomic_add(&p->mesh_polyvertadr, t.mesh_polyvertadr);
    wp::adj_atomic_add(&p->mesh_polyvertnum, t.mesh_polyvertnum);
    wp::adj_atomic_add(&p->mesh_polyvert, t.mesh_polyvert);
    wp::adj_atomic_add(&p->mesh_polymapadr, t.mesh_polymapadr);
    wp::adj_atomic_add(&p->mesh_polymapnum, t.mesh_polymapnum);
    wp::adj_atomic_add(&p->mesh_polymap, t.mesh_polymap);
    wp::adj_atomic_add(&p->index, t.index);
}




struct SupportPoint_e82efc60
{
    wp::vec_t<3, wp::float32> point;
    wp::int32 cached_index;
    wp::int32 vertex_index;


    SupportPoint_e82efc60() = default;
    CUDA_CALLABLE SupportPoint_e82efc60(wp::vec_t<3, wp::float32> const& point,
    wp::int32 const& cached_index = {},
    wp::int32 const& vertex_index = {})
        : point{point}
        , cached_index{cached_index}
        , vertex_index{vertex_index}

    {
    }

    CUDA_CALLABLE SupportPoint_e82efc60& operator += (const SupportPoint_e82efc60& rhs)
    {    point += rhs.point;
    cached_index += rhs.cached_index;
    vertex_index += rhs.vertex_index;

        return *this;}

};

static CUDA_CALLABLE void adj_SupportPoint_e82efc60(wp::vec_t<3, wp::float32> const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::vec_t<3, wp::float32> & adj_point,
    wp::int32 & adj_cached_index,
    wp::int32 & adj_vertex_index,
    SupportPoint_e82efc60 & adj_ret)
{
    adj_point += adj_ret.point;
    adj_cached_index += adj_ret.cached_index;
    adj_vertex_index += adj_ret.vertex_index;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE SupportPoint_e82efc60 add(const SupportPoint_e82efc60& a, const SupportPoint_e82efc60& b)
{
    return SupportPoint_e82efc60();
}

static CUDA_CALLABLE void adj_atomic_add(SupportPoint_e82efc60* p, SupportPoint_e82efc60 t)
{
    wp::adj_atomic_add(&p->point, t.point);
    wp::adj_atomic_add(&p->cached_index, t.cached_index);
    wp::adj_atomic_add(&p->vertex_index, t.vertex_index);
}




struct GJKResult_8184e255
{
    bool separated;
    wp::float32 dist;
    wp::vec_t<3, wp::float32> x1;
    wp::vec_t<3, wp::float32> x2;
    wp::int32 dim;
    wp::mat_t<4, 3, wp::float32> simplex;
    wp::mat_t<4, 3, wp::float32> simplex1;
    wp::mat_t<4, 3, wp::float32> simplex2;
    wp::vec_t<4, wp::int32> simplex_index1;
    wp::vec_t<4, wp::int32> simplex_index2;
    wp::int32 index1;
    wp::int32 index2;


    GJKResult_8184e255() = default;
    CUDA_CALLABLE GJKResult_8184e255(bool const& separated,
    wp::float32 const& dist = {},
    wp::vec_t<3, wp::float32> const& x1 = {},
    wp::vec_t<3, wp::float32> const& x2 = {},
    wp::int32 const& dim = {},
    wp::mat_t<4, 3, wp::float32> const& simplex = {},
    wp::mat_t<4, 3, wp::float32> const& simplex1 = {},
    wp::mat_t<4, 3, wp::float32> const& simplex2 = {},
    wp::vec_t<4, wp::int32> const& simplex_index1 = {},
    wp::vec_t<4, wp::int32> const& simplex_index2 = {},
    wp::int32 const& index1 = {},
    wp::int32 const& index2 = {})
        : separated{separated}
        , dist{dist}
        , x1{x1}
        , x2{x2}
        , dim{dim}
        , simplex{simplex}
        , simplex1{simplex1}
        , simplex2{simplex2}
        , simplex_index1{simplex_index1}
        , simplex_index2{simplex_index2}
        , index1{index1}
        , index2{index2}

    {
    }

    CUDA_CALLABLE GJKResult_8184e255& operator += (const GJKResult_8184e255& rhs)
    {    dist += rhs.dist;
    x1 += rhs.x1;
    x2 += rhs.x2;
    dim += rhs.dim;
    simplex += rhs.simplex;
    simplex1 += rhs.simplex1;
    simplex2 += rhs.simplex2;
    simplex_index1 += rhs.simplex_index1;
    simplex_index2 += rhs.simplex_index2;
    index1 += rhs.index1;
    index2 += rhs.index2;

        return *this;}

};

static CUDA_CALLABLE void adj_GJKResult_8184e255(bool const&,
    wp::float32 const&,
    wp::vec_t<3, wp::float32> const&,
    wp::vec_t<3, wp::float32> const&,
    wp::int32 const&,
    wp::mat_t<4, 3, wp::float32> const&,
    wp::mat_t<4, 3, wp::float32> const&,
    wp::mat_t<4, 3, wp::float32> const&,
    wp::vec_t<4, wp::int32> const&,
    wp::vec_t<4, wp::int32> const&,
    wp::int32 const&,
    wp::int32 const&,
    bool & adj_separated,
    wp::float32 & adj_dist,
    wp::vec_t<3, wp::float32> & adj_x1,
    wp::vec_t<3, wp::float32> & adj_x2,
    wp::int32 & adj_dim,
    wp::mat_t<4, 3, wp::float32> & adj_simplex,
    wp::mat_t<4, 3, wp::float32> & adj_simplex1,
    wp::mat_t<4, 3, wp::float32> & adj_simplex2,
    wp::vec_t<4, wp::int32> & adj_simplex_index1,
    wp::vec_t<4, wp::int32> & adj_simplex_index2,
    wp::int32 & adj_index1,
    wp::int32 & adj_index2,
    GJKResult_8184e255 & adj_ret)
{
    adj_separated += adj_ret.separated;
    adj_dist += adj_ret.dist;
    adj_x1 += adj_ret.x1;
    adj_x2 += adj_ret.x2;
    adj_dim += adj_ret.dim;
    adj_simplex += adj_ret.simplex;
    adj_simplex1 += adj_ret.simplex1;
    adj_simplex2 += adj_ret.simplex2;
    adj_simplex_index1 += adj_ret.simplex_index1;
    adj_simplex_index2 += adj_ret.simplex_index2;
    adj_index1 += adj_ret.index1;
    adj_index2 += adj_ret.index2;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE GJKResult_8184e255 add(const GJKResult_8184e255& a, const GJKResult_8184e255& b)
{
    return GJKResult_8184e255();
}

static CUDA_CALLABLE void adj_atomic_add(GJKResult_8184e255* p, GJKResult_8184e255 t)
{
    wp::adj_atomic_add(&p->separated, t.separated);
    wp::adj_atomic_add(&p->dist, t.dist);
    wp::adj_atomic_add(&p->x1, t.x1);
    wp::adj_atomic_add(&p->x2, t.x2);
    wp::adj_atomic_add(&p->dim, t.dim);
    wp::adj_atomic_add(&p->simplex, t.simplex);
    wp::adj_atomic_add(&p->simplex1, t.simplex1);
    wp::adj_atomic_add(&p->simplex2, t.simplex2);
    wp::adj_atomic_add(&p->simplex_index1, t.simplex_index1);
    wp::adj_atomic_add(&p->simplex_index2, t.simplex_index2);
    wp::adj_atomic_add(&p->index1, t.index1);
    wp::adj_atomic_add(&p->index2, t.index2);
}




struct Polytope_10582b13
{
    wp::int32 status;
    wp::array_t<wp::vec_t<3, wp::float32>> vert;
    wp::array_t<wp::int32> vert_index;
    wp::int32 nvert;
    wp::vec_t<3, wp::float32> center;
    wp::array_t<wp::int32> face;
    wp::array_t<wp::vec_t<3, wp::float32>> face_pr;
    wp::array_t<wp::float32> face_norm2;
    wp::int32 nface;
    wp::array_t<wp::int32> horizon;
    wp::int32 nhorizon;


    Polytope_10582b13() = default;
    CUDA_CALLABLE Polytope_10582b13(wp::int32 const& status,
    wp::array_t<wp::vec_t<3, wp::float32>> const& vert = {},
    wp::array_t<wp::int32> const& vert_index = {},
    wp::int32 const& nvert = {},
    wp::vec_t<3, wp::float32> const& center = {},
    wp::array_t<wp::int32> const& face = {},
    wp::array_t<wp::vec_t<3, wp::float32>> const& face_pr = {},
    wp::array_t<wp::float32> const& face_norm2 = {},
    wp::int32 const& nface = {},
    wp::array_t<wp::int32> const& horizon = {},
    wp::int32 const& nhorizon = {})
        : status{status}
        , vert{vert}
        , vert_index{vert_index}
        , nvert{nvert}
        , center{center}
        , face{face}
        , face_pr{face_pr}
        , face_norm2{face_norm2}
        , nface{nface}
        , horizon{horizon}
        , nhorizon{nhorizon}

    {
    }

    CUDA_CALLABLE Polytope_10582b13& operator += (const Polytope_10582b13& rhs)
    {    status += rhs.status;
    nvert += rhs.nvert;
    center += rhs.center;
    nface += rhs.nface;
    nhorizon += rhs.nhorizon;

        return *this;}

};

static CUDA_CALLABLE void adj_Polytope_10582b13(wp::int32 const&,
    wp::array_t<wp::vec_t<3, wp::float32>> const&,
    wp::array_t<wp::int32> const&,
    wp::int32 const&,
    wp::vec_t<3, wp::float32> const&,
    wp::array_t<wp::int32> const&,
    wp::array_t<wp::vec_t<3, wp::float32>> const&,
    wp::array_t<wp::float32> const&,
    wp::int32 const&,
    wp::array_t<wp::int32> const&,
    wp::int32 const&,
    wp::int32 & adj_status,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_vert,
    wp::array_t<wp::int32> & adj_vert_index,
    wp::int32 & adj_nvert,
    wp::vec_t<3, wp::float32> & adj_center,
    wp::array_t<wp::int32> & adj_face,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_face_pr,
    wp::array_t<wp::float32> & adj_face_norm2,
    wp::int32 & adj_nface,
    wp::array_t<wp::int32> & adj_horizon,
    wp::int32 & adj_nhorizon,
    Polytope_10582b13 & adj_ret)
{
    adj_status += adj_ret.status;
    adj_vert = adj_ret.vert;
    adj_vert_index = adj_ret.vert_index;
    adj_nvert += adj_ret.nvert;
    adj_center += adj_ret.center;
    adj_face = adj_ret.face;
    adj_face_pr = adj_ret.face_pr;
    adj_face_norm2 = adj_ret.face_norm2;
    adj_nface += adj_ret.nface;
    adj_horizon = adj_ret.horizon;
    adj_nhorizon += adj_ret.nhorizon;
}

// Required when compiling adjoints. Struct helpers are static: a generated
// struct may be instantiated in more than one translation unit that is later
// linked into one program (e.g. two Warp foreign functions sharing a struct),
// so they must not be strong external symbols.
static CUDA_CALLABLE Polytope_10582b13 add(const Polytope_10582b13& a, const Polytope_10582b13& b)
{
    return Polytope_10582b13();
}

static CUDA_CALLABLE void adj_atomic_add(Polytope_10582b13* p, Polytope_10582b13 t)
{
    wp::adj_atomic_add(&p->status, t.status);
    wp::adj_atomic_add(&p->vert, t.vert);
    wp::adj_atomic_add(&p->vert_index, t.vert_index);
    wp::adj_atomic_add(&p->nvert, t.nvert);
    wp::adj_atomic_add(&p->center, t.center);
    wp::adj_atomic_add(&p->face, t.face);
    wp::adj_atomic_add(&p->face_pr, t.face_pr);
    wp::adj_atomic_add(&p->face_norm2, t.face_norm2);
    wp::adj_atomic_add(&p->nface, t.nface);
    wp::adj_atomic_add(&p->horizon, t.horizon);
    wp::adj_atomic_add(&p->nhorizon, t.nhorizon);
}




// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:120
static SupportPoint_e82efc60 support_0(
    Geom_4022bfa7 var_geom,
    wp::int32 var_geomtype,
    wp::vec_t<3, wp::float32> var_dir)
{
    //---------
    // primal vars
    SupportPoint_e82efc60 var_0;
    const wp::int32 var_1 = -1;
    const wp::int32 var_2 = -1;
    const wp::int32 var_3 = 2;
    bool var_4;
    wp::vec_t<3, wp::float32>* var_5;
    wp::vec_t<3, wp::float32>* var_6;
    const wp::int32 var_7 = 0;
    wp::float32 var_8;
    wp::vec_t<3, wp::float32> var_9;
    const wp::float32 var_10 = 0.5;
    wp::float32* var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::vec_t<3, wp::float32> var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::vec_t<3, wp::float32> var_17;
    wp::mat_t<3, 3, wp::float32>* var_18;
    wp::mat_t<3, 3, wp::float32> var_19;
    wp::mat_t<3, 3, wp::float32> var_20;
    wp::vec_t<3, wp::float32> var_21;
    const wp::int32 var_22 = 6;
    bool var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32>* var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::mat_t<3, 3, wp::float32>* var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::mat_t<3, 3, wp::float32> var_30;
    wp::vec_t<3, wp::float32>* var_31;
    wp::vec_t<3, wp::float32> var_32;
    wp::vec_t<3, wp::float32> var_33;
    const wp::int32 var_34 = 0;
    wp::float32 var_35;
    const wp::float32 var_36 = 0.0;
    bool var_37;
    const wp::int32 var_38 = 1;
    const wp::int32 var_39 = 0;
    wp::int32 var_40;
    wp::int32* var_41;
    const wp::int32 var_42 = 1;
    wp::float32 var_43;
    const wp::float32 var_44 = 0.0;
    bool var_45;
    const wp::int32 var_46 = 2;
    const wp::int32 var_47 = 0;
    wp::int32 var_48;
    wp::int32 var_49;
    wp::int32 var_50;
    wp::int32* var_51;
    const wp::int32 var_52 = 2;
    wp::float32 var_53;
    const wp::float32 var_54 = 0.0;
    bool var_55;
    const wp::int32 var_56 = 4;
    const wp::int32 var_57 = 0;
    wp::int32 var_58;
    wp::int32 var_59;
    wp::int32 var_60;
    const wp::int32 var_61 = 3;
    bool var_62;
    wp::vec_t<3, wp::float32>* var_63;
    const wp::int32 var_64 = 0;
    wp::float32 var_65;
    wp::vec_t<3, wp::float32> var_66;
    wp::vec_t<3, wp::float32> var_67;
    const wp::int32 var_68 = 2;
    const wp::int32 var_69 = 2;
    wp::float32 var_70;
    wp::float32 var_71;
    wp::vec_t<3, wp::float32>* var_72;
    const wp::int32 var_73 = 1;
    wp::float32 var_74;
    wp::vec_t<3, wp::float32> var_75;
    wp::float32 var_76;
    wp::mat_t<3, 3, wp::float32>* var_77;
    wp::vec_t<3, wp::float32> var_78;
    wp::mat_t<3, 3, wp::float32> var_79;
    wp::vec_t<3, wp::float32>* var_80;
    wp::vec_t<3, wp::float32> var_81;
    wp::vec_t<3, wp::float32> var_82;
    const wp::int32 var_83 = 4;
    bool var_84;
    wp::vec_t<3, wp::float32>* var_85;
    wp::vec_t<3, wp::float32> var_86;
    wp::vec_t<3, wp::float32> var_87;
    wp::vec_t<3, wp::float32> var_88;
    wp::vec_t<3, wp::float32>* var_89;
    wp::vec_t<3, wp::float32> var_90;
    wp::vec_t<3, wp::float32> var_91;
    wp::mat_t<3, 3, wp::float32>* var_92;
    wp::vec_t<3, wp::float32> var_93;
    wp::mat_t<3, 3, wp::float32> var_94;
    wp::vec_t<3, wp::float32>* var_95;
    wp::vec_t<3, wp::float32> var_96;
    wp::vec_t<3, wp::float32> var_97;
    const wp::int32 var_98 = 5;
    bool var_99;
    const wp::float32 var_100 = 0.0;
    const wp::float32 var_101 = 0.0;
    const wp::float32 var_102 = 0.0;
    wp::vec_t<3, wp::float32> var_103;
    const wp::int32 var_104 = 0;
    wp::float32 var_105;
    const wp::int32 var_106 = 0;
    wp::float32 var_107;
    wp::float32 var_108;
    const wp::int32 var_109 = 1;
    wp::float32 var_110;
    const wp::int32 var_111 = 1;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    const wp::float32 var_116 = 1e-15;
    bool var_117;
    wp::vec_t<3, wp::float32>* var_118;
    const wp::int32 var_119 = 0;
    wp::float32 var_120;
    wp::vec_t<3, wp::float32> var_121;
    wp::float32 var_122;
    const wp::int32 var_123 = 0;
    wp::float32 var_124;
    wp::float32 var_125;
    const wp::int32 var_126 = 0;
    const wp::int32 var_127 = 1;
    wp::float32 var_128;
    wp::float32 var_129;
    const wp::int32 var_130 = 1;
    const wp::int32 var_131 = 2;
    wp::float32 var_132;
    const wp::float32 var_133 = 0.0;
    bool var_134;
    wp::vec_t<3, wp::float32>* var_135;
    const wp::int32 var_136 = 1;
    wp::float32 var_137;
    wp::vec_t<3, wp::float32> var_138;
    wp::vec_t<3, wp::float32>* var_139;
    const wp::int32 var_140 = 1;
    wp::float32 var_141;
    wp::vec_t<3, wp::float32> var_142;
    wp::float32 var_143;
    wp::float32 var_144;
    const wp::int32 var_145 = 2;
    const wp::int32 var_146 = 2;
    wp::float32 var_147;
    const wp::float32 var_148 = 0.0;
    bool var_149;
    const wp::int32 var_150 = 0;
    const wp::int32 var_151 = 1;
    wp::int32 var_152;
    wp::mat_t<3, 3, wp::float32>* var_153;
    wp::vec_t<3, wp::float32> var_154;
    wp::mat_t<3, 3, wp::float32> var_155;
    wp::vec_t<3, wp::float32>* var_156;
    wp::vec_t<3, wp::float32> var_157;
    wp::vec_t<3, wp::float32> var_158;
    const wp::int32 var_159 = 7;
    bool var_160;
    const wp::float32 var_161 = -1e+30;
    wp::float32 var_162;
    bool var_163;
    wp::int32* var_164;
    const wp::int32 var_165 = -1;
    bool var_166;
    wp::int32 var_167;
    wp::int32* var_168;
    const wp::int32 var_169 = 10;
    bool var_170;
    wp::int32 var_171;
    wp::int32* var_172;
    const wp::int32 var_173 = -1;
    bool var_174;
    wp::int32 var_175;
    wp::int32* var_176;
    wp::int32 var_177;
    wp::int32 var_178;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_179;
    wp::int32* var_180;
    wp::int32 var_181;
    wp::array_t<wp::vec_t<3, wp::float32>> var_182;
    wp::vec_t<3, wp::float32>* var_183;
    wp::float32 var_184;
    const wp::int32 var_185 = 1;
    wp::vec_t<3, wp::float32> var_186;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_187;
    wp::int32* var_188;
    wp::int32 var_189;
    wp::array_t<wp::vec_t<3, wp::float32>> var_190;
    wp::vec_t<3, wp::float32>* var_191;
    wp::vec_t<3, wp::float32> var_192;
    const wp::int32 var_193 = 1;
    wp::vec_t<3, wp::float32> var_194;
    wp::float32 var_195;
    wp::int32* var_196;
    wp::range_t var_197;
    wp::int32 var_198;
    wp::int32 var_199;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_200;
    wp::int32* var_201;
    wp::int32 var_202;
    wp::int32 var_203;
    wp::array_t<wp::vec_t<3, wp::float32>> var_204;
    wp::vec_t<3, wp::float32>* var_205;
    wp::vec_t<3, wp::float32> var_206;
    const wp::int32 var_207 = 1;
    wp::vec_t<3, wp::float32> var_208;
    wp::float32 var_209;
    bool var_210;
    wp::float32 var_211;
    wp::int32* var_212;
    wp::int32 var_213;
    wp::int32 var_214;
    wp::float32 var_215;
    wp::int32* var_216;
    wp::int32* var_217;
    wp::int32 var_218;
    wp::int32 var_219;
    wp::int32 var_220;
    wp::array_t<wp::int32>* var_221;
    wp::int32* var_222;
    wp::int32 var_223;
    wp::array_t<wp::int32> var_224;
    wp::int32* var_225;
    wp::int32 var_226;
    const wp::int32 var_227 = 1;
    wp::int32 var_228;
    wp::int32* var_229;
    const wp::int32 var_230 = 2;
    wp::int32 var_231;
    wp::int32 var_232;
    wp::int32* var_233;
    const wp::int32 var_234 = 2;
    wp::int32 var_235;
    wp::int32 var_236;
    wp::int32 var_237;
    wp::int32* var_238;
    const wp::int32 var_239 = 2;
    wp::int32 var_240;
    wp::int32 var_241;
    const wp::int32 var_242 = 2;
    wp::int32 var_243;
    wp::int32 var_244;
    const wp::int32 var_245 = -1;
    wp::int32 var_246;
    wp::int32* var_247;
    const wp::int32 var_248 = -1;
    bool var_249;
    wp::int32 var_250;
    wp::int32* var_251;
    const wp::int32 var_252 = 0;
    wp::int32 var_253;
    wp::int32 var_254;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_255;
    wp::int32* var_256;
    wp::array_t<wp::int32>* var_257;
    wp::int32 var_258;
    wp::array_t<wp::int32> var_259;
    wp::int32* var_260;
    wp::int32 var_261;
    wp::int32 var_262;
    const wp::int32 var_263 = 1;
    wp::int32 var_264;
    wp::array_t<wp::vec_t<3, wp::float32>> var_265;
    wp::vec_t<3, wp::float32>* var_266;
    wp::float32 var_267;
    const wp::int32 var_268 = 1;
    wp::vec_t<3, wp::float32> var_269;
    bool var_270;
    wp::int32 var_271;
    wp::array_t<wp::int32>* var_272;
    wp::int32 var_273;
    wp::array_t<wp::int32> var_274;
    wp::int32* var_275;
    wp::int32 var_276;
    const wp::int32 var_277 = 1;
    wp::int32 var_278;
    wp::array_t<wp::int32>* var_279;
    wp::int32 var_280;
    wp::array_t<wp::int32> var_281;
    wp::int32* var_282;
    wp::int32 var_283;
    const wp::int32 var_284 = 1;
    wp::int32 var_285;
    const wp::int32 var_286 = 0;
    bool var_287;
    wp::array_t<wp::int32>* var_288;
    wp::int32 var_289;
    wp::array_t<wp::int32> var_290;
    wp::int32* var_291;
    wp::int32 var_292;
    const wp::int32 var_293 = 1;
    wp::int32 var_294;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_295;
    wp::int32* var_296;
    wp::int32 var_297;
    wp::int32 var_298;
    wp::array_t<wp::vec_t<3, wp::float32>> var_299;
    wp::vec_t<3, wp::float32>* var_300;
    wp::float32 var_301;
    const wp::int32 var_302 = 1;
    wp::vec_t<3, wp::float32> var_303;
    bool var_304;
    wp::int32 var_305;
    bool var_306;
    wp::float32 var_307;
    const wp::int32 var_308 = 1;
    wp::int32 var_309;
    wp::array_t<wp::int32>* var_310;
    wp::int32 var_311;
    wp::array_t<wp::int32> var_312;
    wp::int32* var_313;
    wp::int32 var_314;
    const wp::int32 var_315 = 1;
    wp::int32 var_316;
    wp::array_t<wp::int32>* var_317;
    wp::int32 var_318;
    wp::array_t<wp::int32> var_319;
    wp::int32* var_320;
    wp::int32 var_321;
    const wp::int32 var_322 = 1;
    wp::int32 var_323;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_324;
    wp::int32* var_325;
    wp::int32* var_326;
    wp::int32 var_327;
    wp::int32 var_328;
    wp::int32 var_329;
    wp::array_t<wp::vec_t<3, wp::float32>> var_330;
    wp::vec_t<3, wp::float32>* var_331;
    wp::vec_t<3, wp::float32> var_332;
    const wp::int32 var_333 = 1;
    wp::vec_t<3, wp::float32> var_334;
    wp::float32 var_335;
    wp::int32 var_336;
    wp::float32 var_337;
    wp::mat_t<3, 3, wp::float32>* var_338;
    wp::vec_t<3, wp::float32>* var_339;
    wp::vec_t<3, wp::float32> var_340;
    wp::mat_t<3, 3, wp::float32> var_341;
    wp::vec_t<3, wp::float32> var_342;
    wp::vec_t<3, wp::float32>* var_343;
    wp::vec_t<3, wp::float32> var_344;
    wp::vec_t<3, wp::float32> var_345;
    const wp::int32 var_346 = 1;
    bool var_347;
    const wp::float32 var_348 = -1e+30;
    wp::float32 var_349;
    const wp::int32 var_350 = 2;
    wp::float32 var_351;
    const wp::float32 var_352 = 0.0;
    bool var_353;
    const wp::int32 var_354 = -2;
    const wp::int32 var_355 = -3;
    wp::int32 var_356;
    const wp::int32 var_357 = 0;
    wp::mat_t<6, 3, wp::float32>* var_358;
    wp::vec_t<3, wp::float32> var_359;
    wp::mat_t<6, 3, wp::float32> var_360;
    wp::float32 var_361;
    bool var_362;
    wp::float32 var_363;
    wp::float32 var_364;
    const wp::int32 var_365 = 1;
    wp::mat_t<6, 3, wp::float32>* var_366;
    wp::vec_t<3, wp::float32> var_367;
    wp::mat_t<6, 3, wp::float32> var_368;
    wp::float32 var_369;
    bool var_370;
    wp::float32 var_371;
    wp::float32 var_372;
    const wp::int32 var_373 = 2;
    wp::mat_t<6, 3, wp::float32>* var_374;
    wp::vec_t<3, wp::float32> var_375;
    wp::mat_t<6, 3, wp::float32> var_376;
    wp::float32 var_377;
    bool var_378;
    wp::float32 var_379;
    wp::float32 var_380;
    const wp::int32 var_381 = 3;
    wp::mat_t<6, 3, wp::float32>* var_382;
    wp::vec_t<3, wp::float32> var_383;
    wp::mat_t<6, 3, wp::float32> var_384;
    wp::float32 var_385;
    bool var_386;
    wp::float32 var_387;
    wp::float32 var_388;
    const wp::int32 var_389 = 4;
    wp::mat_t<6, 3, wp::float32>* var_390;
    wp::vec_t<3, wp::float32> var_391;
    wp::mat_t<6, 3, wp::float32> var_392;
    wp::float32 var_393;
    bool var_394;
    wp::float32 var_395;
    wp::float32 var_396;
    const wp::int32 var_397 = 5;
    wp::mat_t<6, 3, wp::float32>* var_398;
    wp::vec_t<3, wp::float32> var_399;
    wp::mat_t<6, 3, wp::float32> var_400;
    wp::float32 var_401;
    bool var_402;
    wp::float32 var_403;
    wp::float32 var_404;
    const wp::int32 var_405 = 999;
    bool var_406;
    wp::mat_t<3, 3, wp::float32>* var_407;
    const wp::int32 var_408 = 0;
    wp::slice_t var_409;
    const wp::int32 var_410 = 0;
    const wp::int32 var_411 = 3;
    const wp::int32 var_412 = 1;
    wp::vec_t<3, wp::float32> var_413;
    wp::mat_t<3, 3, wp::float32> var_414;
    wp::mat_t<3, 3, wp::float32>* var_415;
    const wp::int32 var_416 = 1;
    wp::slice_t var_417;
    const wp::int32 var_418 = 0;
    const wp::int32 var_419 = 3;
    const wp::int32 var_420 = 1;
    wp::vec_t<3, wp::float32> var_421;
    wp::mat_t<3, 3, wp::float32> var_422;
    wp::mat_t<3, 3, wp::float32>* var_423;
    const wp::int32 var_424 = 2;
    wp::slice_t var_425;
    const wp::int32 var_426 = 0;
    const wp::int32 var_427 = 3;
    const wp::int32 var_428 = 1;
    wp::vec_t<3, wp::float32> var_429;
    wp::mat_t<3, 3, wp::float32> var_430;
    wp::float32 var_431;
    wp::float32 var_432;
    wp::float32 var_433;
    bool var_434;
    bool var_435;
    bool var_436;
    bool var_437;
    const wp::int32 var_438 = 105;
    bool var_439;
    wp::mat_t<6, 3, wp::float32>* var_440;
    const wp::int32 var_441 = 0;
    wp::vec_t<3, wp::float32> var_442;
    wp::mat_t<6, 3, wp::float32> var_443;
    wp::mat_t<6, 3, wp::float32>* var_444;
    const wp::int32 var_445 = 1;
    wp::vec_t<3, wp::float32> var_446;
    wp::mat_t<6, 3, wp::float32> var_447;
    wp::mat_t<6, 3, wp::float32>* var_448;
    const wp::int32 var_449 = 2;
    wp::vec_t<3, wp::float32> var_450;
    wp::mat_t<6, 3, wp::float32> var_451;
    wp::mat_t<6, 3, wp::float32>* var_452;
    const wp::int32 var_453 = 3;
    wp::vec_t<3, wp::float32> var_454;
    wp::mat_t<6, 3, wp::float32> var_455;
    wp::float32 var_456;
    wp::float32 var_457;
    wp::float32 var_458;
    wp::float32 var_459;
    bool var_460;
    bool var_461;
    bool var_462;
    bool var_463;
    bool var_464;
    bool var_465;
    bool var_466;
    bool var_467;
    wp::float32 var_468;
    wp::float32 var_469;
    wp::float32 var_470;
    wp::float32 var_471;
    wp::float32 var_472;
    wp::int32 var_473;
    wp::vec_t<3, wp::float32> var_474;
    wp::float32 var_475;
    wp::vec_t<3, wp::float32> var_476;
    wp::vec_t<3, wp::float32> var_477;
    wp::vec_t<3, wp::float32> var_478;
    wp::float32* var_479;
    const wp::float32 var_480 = 0.0;
    bool var_481;
    wp::float32 var_482;
    wp::vec_t<3, wp::float32>* var_483;
    const wp::float32 var_484 = 0.5;
    wp::float32* var_485;
    wp::float32 var_486;
    wp::float32 var_487;
    wp::vec_t<3, wp::float32> var_488;
    wp::vec_t<3, wp::float32> var_489;
    wp::vec_t<3, wp::float32> var_490;
    //---------
    // forward
    // def support(geom: Geom, geomtype: int, dir: wp.vec3) -> SupportPoint:                  <L 121>
    // sp = SupportPoint()                                                                    <L 122>
    var_0 = SupportPoint_e82efc60();
    // sp.cached_index = -1                                                                   <L 123>
    var_0.cached_index = var_1;
    // sp.vertex_index = -1                                                                   <L 124>
    var_0.vertex_index = var_2;
    // if geomtype == GeomType.SPHERE:                                                        <L 125>
    var_4 = (var_geomtype == var_3);
    if (var_4) {
        // sp.point = geom.pos + (geom.size[0] + 0.5 * geom.margin) * dir                     <L 126>
        var_5 = &((var_geom).pos);
        var_6 = &((var_geom).size);
        var_9 = wp::load(var_6);
        var_8 = wp::extract(var_9, var_7);
        var_11 = &((var_geom).margin);
        var_13 = wp::load(var_11);
        var_12 = wp::mul(var_10, var_13);
        var_14 = wp::add(var_8, var_12);
        var_15 = wp::mul(var_14, var_dir);
        var_17 = wp::load(var_5);
        var_16 = wp::add(var_17, var_15);
        var_0.point = var_16;
        // return sp                                                                          <L 127>
        return var_0;
    }
    // local_dir = wp.transpose(geom.rot) @ dir                                               <L 129>
    var_18 = &((var_geom).rot);
    var_20 = wp::load(var_18);
    var_19 = wp::transpose(var_20);
    var_21 = wp::mul(var_19, var_dir);
    // if geomtype == GeomType.BOX:                                                           <L 130>
    var_23 = (var_geomtype == var_22);
    if (var_23) {
        // tmp = wp.sign(local_dir)                                                           <L 131>
        var_24 = wp::sign(var_21);
        // res = wp.cw_mul(tmp, geom.size)                                                    <L 132>
        var_25 = &((var_geom).size);
        var_27 = wp::load(var_25);
        var_26 = wp::cw_mul(var_24, var_27);
        // sp.point = geom.rot @ res + geom.pos                                               <L 133>
        var_28 = &((var_geom).rot);
        var_30 = wp::load(var_28);
        var_29 = wp::mul(var_30, var_26);
        var_31 = &((var_geom).pos);
        var_33 = wp::load(var_31);
        var_32 = wp::add(var_29, var_33);
        var_0.point = var_32;
        // sp.vertex_index = wp.where(tmp[0] > 0.0, 1, 0)                                     <L 134>
        var_35 = wp::extract(var_24, var_34);
        var_37 = (var_35 > var_36);
        var_40 = wp::where(var_37, var_38, var_39);
        var_0.vertex_index = var_40;
        // sp.vertex_index += wp.where(tmp[1] > 0.0, 2, 0)                                    <L 135>
        var_41 = &((var_0).vertex_index);
        var_43 = wp::extract(var_24, var_42);
        var_45 = (var_43 > var_44);
        var_48 = wp::where(var_45, var_46, var_47);
        var_50 = wp::load(var_41);
        var_49 = wp::add(var_50, var_48);
        var_0.vertex_index = var_49;
        // sp.vertex_index += wp.where(tmp[2] > 0.0, 4, 0)                                    <L 136>
        var_51 = &((var_0).vertex_index);
        var_53 = wp::extract(var_24, var_52);
        var_55 = (var_53 > var_54);
        var_58 = wp::where(var_55, var_56, var_57);
        var_60 = wp::load(var_51);
        var_59 = wp::add(var_60, var_58);
        var_0.vertex_index = var_59;
    }
    else {
        // elif geomtype == GeomType.CAPSULE:                                                 <L 137>
        var_62 = (var_geomtype == var_61);
        if (var_62) {
            // res = local_dir * geom.size[0]                                                 <L 138>
            var_63 = &((var_geom).size);
            var_66 = wp::load(var_63);
            var_65 = wp::extract(var_66, var_64);
            var_67 = wp::mul(var_21, var_65);
            // res[2] += wp.sign(local_dir[2]) * geom.size[1]                                 <L 140>
            var_70 = wp::extract(var_21, var_69);
            var_71 = wp::sign(var_70);
            var_72 = &((var_geom).size);
            var_75 = wp::load(var_72);
            var_74 = wp::extract(var_75, var_73);
            var_76 = wp::mul(var_71, var_74);
            wp::add_inplace(var_67, var_68, var_76);
            // sp.point = geom.rot @ res + geom.pos                                           <L 141>
            var_77 = &((var_geom).rot);
            var_79 = wp::load(var_77);
            var_78 = wp::mul(var_79, var_67);
            var_80 = &((var_geom).pos);
            var_82 = wp::load(var_80);
            var_81 = wp::add(var_78, var_82);
            var_0.point = var_81;
        }
        else {
            // elif geomtype == GeomType.ELLIPSOID:                                           <L 142>
            var_84 = (var_geomtype == var_83);
            if (var_84) {
                // res = wp.cw_mul(local_dir, geom.size)                                      <L 143>
                var_85 = &((var_geom).size);
                var_87 = wp::load(var_85);
                var_86 = wp::cw_mul(var_21, var_87);
                // res = wp.normalize(res)                                                    <L 144>
                var_88 = wp::normalize(var_86);
                // res = wp.cw_mul(res, geom.size)                                            <L 146>
                var_89 = &((var_geom).size);
                var_91 = wp::load(var_89);
                var_90 = wp::cw_mul(var_88, var_91);
                // sp.point = geom.rot @ res + geom.pos                                       <L 147>
                var_92 = &((var_geom).rot);
                var_94 = wp::load(var_92);
                var_93 = wp::mul(var_94, var_90);
                var_95 = &((var_geom).pos);
                var_97 = wp::load(var_95);
                var_96 = wp::add(var_93, var_97);
                var_0.point = var_96;
            }
            else {
                // elif geomtype == GeomType.CYLINDER:                                        <L 148>
                var_99 = (var_geomtype == var_98);
                if (var_99) {
                    // res = wp.vec3(0.0, 0.0, 0.0)                                           <L 149>
                    var_103 = wp::vec_t<3, wp::float32>(var_100, var_101, var_102);
                    // d = wp.sqrt(local_dir[0] * local_dir[0] + local_dir[1] * local_dir[1])       <L 151>
                    var_105 = wp::extract(var_21, var_104);
                    var_107 = wp::extract(var_21, var_106);
                    var_108 = wp::mul(var_105, var_107);
                    var_110 = wp::extract(var_21, var_109);
                    var_112 = wp::extract(var_21, var_111);
                    var_113 = wp::mul(var_110, var_112);
                    var_114 = wp::add(var_108, var_113);
                    var_115 = wp::sqrt(var_114);
                    // if d > MINVAL:                                                         <L 152>
                    var_117 = (var_115 > var_116);
                    if (var_117) {
                        // scl = geom.size[0] / d                                             <L 153>
                        var_118 = &((var_geom).size);
                        var_121 = wp::load(var_118);
                        var_120 = wp::extract(var_121, var_119);
                        var_122 = wp::div(var_120, var_115);
                        // res[0] = local_dir[0] * scl                                        <L 154>
                        var_124 = wp::extract(var_21, var_123);
                        var_125 = wp::mul(var_124, var_122);
                        wp::assign_inplace(var_103, var_126, var_125);
                        // res[1] = local_dir[1] * scl                                        <L 155>
                        var_128 = wp::extract(var_21, var_127);
                        var_129 = wp::mul(var_128, var_122);
                        wp::assign_inplace(var_103, var_130, var_129);
                    }
                    // res[2] = wp.where(local_dir[2] >= 0.0, geom.size[1], -geom.size[1])       <L 157>
                    var_132 = wp::extract(var_21, var_131);
                    var_134 = (var_132 >= var_133);
                    var_135 = &((var_geom).size);
                    var_138 = wp::load(var_135);
                    var_137 = wp::extract(var_138, var_136);
                    var_139 = &((var_geom).size);
                    var_142 = wp::load(var_139);
                    var_141 = wp::extract(var_142, var_140);
                    var_143 = wp::neg(var_141);
                    var_144 = wp::where(var_134, var_137, var_143);
                    wp::assign_inplace(var_103, var_145, var_144);
                    // sp.vertex_index = wp.where(local_dir[2] >= 0.0, 0, 1)                  <L 158>
                    var_147 = wp::extract(var_21, var_146);
                    var_149 = (var_147 >= var_148);
                    var_152 = wp::where(var_149, var_150, var_151);
                    var_0.vertex_index = var_152;
                    // sp.point = geom.rot @ res + geom.pos                                   <L 159>
                    var_153 = &((var_geom).rot);
                    var_155 = wp::load(var_153);
                    var_154 = wp::mul(var_155, var_103);
                    var_156 = &((var_geom).pos);
                    var_158 = wp::load(var_156);
                    var_157 = wp::add(var_154, var_158);
                    var_0.point = var_157;
                }
                else {
                    // elif geomtype == GeomType.MESH:                                        <L 160>
                    var_160 = (var_geomtype == var_159);
                    if (var_160) {
                        // max_dist = float(FLOAT_MIN)                                        <L 161>
                        var_162 = wp::float(var_161);
                        // if geom.graphadr == -1 or geom.vertnum < 10:                       <L 162>
                        var_164 = &((var_geom).graphadr);
                        var_167 = wp::load(var_164);
                        var_166 = (var_167 == var_165);
                        var_163 = var_166;
                        if (!var_163) {
                            var_168 = &((var_geom).vertnum);
                            var_171 = wp::load(var_168);
                            var_170 = (var_171 < var_169);
                            var_163 = var_163 || var_170;
                        }
                        if (var_163) {
                            // if geom.index > -1:                                            <L 163>
                            var_172 = &((var_geom).index);
                            var_175 = wp::load(var_172);
                            var_174 = (var_175 > var_173);
                            if (var_174) {
                                // sp.cached_index = geom.index                               <L 164>
                                var_176 = &((var_geom).index);
                                var_178 = wp::load(var_176);
                                var_177 = wp::copy(var_178);
                                var_0.cached_index = var_177;
                                // max_dist = wp.dot(geom.vert[geom.index], local_dir)        <L 165>
                                var_179 = &((var_geom).vert);
                                var_180 = &((var_geom).index);
                                var_181 = wp::load(var_180);
                                var_182 = wp::load(var_179);
                                var_183 = wp::address(var_182, var_181);
                                var_186 = wp::load(var_183, var_182, var_185);
                                var_184 = wp::dot(var_186, var_21);
                                // sp.point = geom.vert[geom.index]                           <L 166>
                                var_187 = &((var_geom).vert);
                                var_188 = &((var_geom).index);
                                var_189 = wp::load(var_188);
                                var_190 = wp::load(var_187);
                                var_191 = wp::address(var_190, var_189);
                                var_194 = wp::load(var_191, var_190, var_193);
                                var_192 = wp::copy(var_194);
                                var_0.point = var_192;
                            }
                            var_195 = wp::where(var_174, var_184, var_162);
                            // for i in range(geom.vertnum):                                  <L 168>
                            var_196 = &((var_geom).vertnum);
                            var_198 = wp::load(var_196);
                            var_197 = wp::range(var_198);
                            start_for_1:;
                                if (iter_cmp(var_197) == 0) goto end_for_1;
                                var_199 = wp::iter_next(var_197);
                                // vert = geom.vert[geom.vertadr + i]                         <L 169>
                                var_200 = &((var_geom).vert);
                                var_201 = &((var_geom).vertadr);
                                var_203 = wp::load(var_201);
                                var_202 = wp::add(var_203, var_199);
                                var_204 = wp::load(var_200);
                                var_205 = wp::address(var_204, var_202);
                                var_208 = wp::load(var_205, var_204, var_207);
                                var_206 = wp::copy(var_208);
                                // dist = wp.dot(vert, local_dir)                             <L 170>
                                var_209 = wp::dot(var_206, var_21);
                                // if dist > max_dist:                                        <L 171>
                                var_210 = (var_209 > var_195);
                                if (var_210) {
                                    // max_dist = dist                                        <L 172>
                                    var_211 = wp::copy(var_209);
                                    // sp.point = vert                                        <L 173>
                                    var_0.point = var_206;
                                    // sp.cached_index = geom.vertadr + i                     <L 174>
                                    var_212 = &((var_geom).vertadr);
                                    var_214 = wp::load(var_212);
                                    var_213 = wp::add(var_214, var_199);
                                    var_0.cached_index = var_213;
                                }
                                var_215 = wp::where(var_210, var_211, var_195);
                                wp::assign(var_195, var_215);
                                goto start_for_1;
                            end_for_1:;
                            // sp.vertex_index = sp.cached_index - geom.vertadr               <L 175>
                            var_216 = &((var_0).cached_index);
                            var_217 = &((var_geom).vertadr);
                            var_219 = wp::load(var_216);
                            var_220 = wp::load(var_217);
                            var_218 = wp::sub(var_219, var_220);
                            var_0.vertex_index = var_218;
                        }
                        else {
                            // numvert = geom.graph[geom.graphadr]                            <L 177>
                            var_221 = &((var_geom).graph);
                            var_222 = &((var_geom).graphadr);
                            var_223 = wp::load(var_222);
                            var_224 = wp::load(var_221);
                            var_225 = wp::address(var_224, var_223);
                            var_228 = wp::load(var_225, var_224, var_227);
                            var_226 = wp::copy(var_228);
                            // vert_edgeadr = geom.graphadr + 2                               <L 178>
                            var_229 = &((var_geom).graphadr);
                            var_232 = wp::load(var_229);
                            var_231 = wp::add(var_232, var_230);
                            // vert_globalid = geom.graphadr + 2 + numvert                    <L 179>
                            var_233 = &((var_geom).graphadr);
                            var_236 = wp::load(var_233);
                            var_235 = wp::add(var_236, var_234);
                            var_237 = wp::add(var_235, var_226);
                            // edge_localid = geom.graphadr + 2 + 2 * numvert                 <L 180>
                            var_238 = &((var_geom).graphadr);
                            var_241 = wp::load(var_238);
                            var_240 = wp::add(var_241, var_239);
                            var_243 = wp::mul(var_242, var_226);
                            var_244 = wp::add(var_240, var_243);
                            // prev = int(-1)                                                 <L 181>
                            var_246 = wp::int(var_245);
                            // imax = wp.where(geom.index > -1, geom.index, 0)                <L 182>
                            var_247 = &((var_geom).index);
                            var_250 = wp::load(var_247);
                            var_249 = (var_250 > var_248);
                            var_251 = &((var_geom).index);
                            var_254 = wp::load(var_251);
                            var_253 = wp::where(var_249, var_254, var_252);
                            // max_dist = wp.dot(local_dir, geom.vert[geom.vertadr + geom.graph[vert_globalid + imax]])       <L 183>
                            var_255 = &((var_geom).vert);
                            var_256 = &((var_geom).vertadr);
                            var_257 = &((var_geom).graph);
                            var_258 = wp::add(var_237, var_253);
                            var_259 = wp::load(var_257);
                            var_260 = wp::address(var_259, var_258);
                            var_262 = wp::load(var_256);
                            var_264 = wp::load(var_260, var_259, var_263);
                            var_261 = wp::add(var_262, var_264);
                            var_265 = wp::load(var_255);
                            var_266 = wp::address(var_265, var_261);
                            var_269 = wp::load(var_266, var_265, var_268);
                            var_267 = wp::dot(var_21, var_269);
                            // while imax != prev:                                            <L 186>
                            start_while_3:;
                            var_270 = (var_253 != var_246);
                            if ((var_270) == false) goto end_while_3;
                                // prev = imax                                                <L 187>
                                var_271 = wp::copy(var_253);
                                // i = geom.graph[vert_edgeadr + imax]                        <L 188>
                                var_272 = &((var_geom).graph);
                                var_273 = wp::add(var_231, var_253);
                                var_274 = wp::load(var_272);
                                var_275 = wp::address(var_274, var_273);
                                var_278 = wp::load(var_275, var_274, var_277);
                                var_276 = wp::copy(var_278);
                                // subidx = geom.graph[edge_localid + i]                      <L 189>
                                var_279 = &((var_geom).graph);
                                var_280 = wp::add(var_244, var_276);
                                var_281 = wp::load(var_279);
                                var_282 = wp::address(var_281, var_280);
                                var_285 = wp::load(var_282, var_281, var_284);
                                var_283 = wp::copy(var_285);
                                // while subidx >= 0:                                         <L 190>
                                start_while_5:;
                                var_287 = (var_283 >= var_286);
                                if ((var_287) == false) goto end_while_5;
                                    // idx = geom.graph[vert_globalid + subidx]               <L 191>
                                    var_288 = &((var_geom).graph);
                                    var_289 = wp::add(var_237, var_283);
                                    var_290 = wp::load(var_288);
                                    var_291 = wp::address(var_290, var_289);
                                    var_294 = wp::load(var_291, var_290, var_293);
                                    var_292 = wp::copy(var_294);
                                    // dist = wp.dot(local_dir, geom.vert[geom.vertadr + idx])       <L 192>
                                    var_295 = &((var_geom).vert);
                                    var_296 = &((var_geom).vertadr);
                                    var_298 = wp::load(var_296);
                                    var_297 = wp::add(var_298, var_292);
                                    var_299 = wp::load(var_295);
                                    var_300 = wp::address(var_299, var_297);
                                    var_303 = wp::load(var_300, var_299, var_302);
                                    var_301 = wp::dot(var_21, var_303);
                                    // imax = wp.where(dist > max_dist, subidx, imax)         <L 193>
                                    var_304 = (var_301 > var_267);
                                    var_305 = wp::where(var_304, var_283, var_253);
                                    // max_dist = wp.where(dist > max_dist, dist, max_dist)       <L 194>
                                    var_306 = (var_301 > var_267);
                                    var_307 = wp::where(var_306, var_301, var_267);
                                    // i += 1                                                 <L 195>
                                    var_309 = wp::add(var_276, var_308);
                                    // subidx = geom.graph[edge_localid + i]                  <L 196>
                                    var_310 = &((var_geom).graph);
                                    var_311 = wp::add(var_244, var_309);
                                    var_312 = wp::load(var_310);
                                    var_313 = wp::address(var_312, var_311);
                                    var_316 = wp::load(var_313, var_312, var_315);
                                    var_314 = wp::copy(var_316);
                                    wp::assign(var_267, var_307);
                                    wp::assign(var_253, var_305);
                                    wp::assign(var_276, var_309);
                                    wp::assign(var_283, var_314);
    goto start_while_5;
    end_while_5:;
                                wp::assign(var_246, var_271);
    goto start_while_3;
    end_while_3:;
                            // sp.cached_index = imax                                         <L 198>
                            var_0.cached_index = var_253;
                            // sp.vertex_index = geom.graph[vert_globalid + imax]             <L 199>
                            var_317 = &((var_geom).graph);
                            var_318 = wp::add(var_237, var_253);
                            var_319 = wp::load(var_317);
                            var_320 = wp::address(var_319, var_318);
                            var_323 = wp::load(var_320, var_319, var_322);
                            var_321 = wp::copy(var_323);
                            var_0.vertex_index = var_321;
                            // sp.point = geom.vert[geom.vertadr + sp.vertex_index]           <L 200>
                            var_324 = &((var_geom).vert);
                            var_325 = &((var_geom).vertadr);
                            var_326 = &((var_0).vertex_index);
                            var_328 = wp::load(var_325);
                            var_329 = wp::load(var_326);
                            var_327 = wp::add(var_328, var_329);
                            var_330 = wp::load(var_324);
                            var_331 = wp::address(var_330, var_327);
                            var_334 = wp::load(var_331, var_330, var_333);
                            var_332 = wp::copy(var_334);
                            var_0.point = var_332;
                        }
                        var_335 = wp::where(var_163, var_195, var_267);
                        var_336 = wp::where(var_163, var_199, var_276);
                        var_337 = wp::where(var_163, var_209, var_301);
                        // sp.point = geom.rot @ sp.point + geom.pos                          <L 202>
                        var_338 = &((var_geom).rot);
                        var_339 = &((var_0).point);
                        var_341 = wp::load(var_338);
                        var_342 = wp::load(var_339);
                        var_340 = wp::mul(var_341, var_342);
                        var_343 = &((var_geom).pos);
                        var_345 = wp::load(var_343);
                        var_344 = wp::add(var_340, var_345);
                        var_0.point = var_344;
                    }
                    else {
                        // elif geomtype == GeomType.HFIELD:                                  <L 203>
                        var_347 = (var_geomtype == var_346);
                        if (var_347) {
                            // max_dist = float(FLOAT_MIN)                                    <L 204>
                            var_349 = wp::float(var_348);
                            // sp.vertex_index = wp.where(dir[2] < 0.0, -2, -3)               <L 206>
                            var_351 = wp::extract(var_dir, var_350);
                            var_353 = (var_351 < var_352);
                            var_356 = wp::where(var_353, var_354, var_355);
                            var_0.vertex_index = var_356;
                            // for i in range(6):                                             <L 207>
                            // vert = geom.polyvert[i]                                        <L 208>
                            var_358 = &((var_geom).polyvert);
                            var_360 = wp::load(var_358);
                            var_359 = wp::extract(var_360, var_357);
                            // dist = wp.dot(vert, dir)                                       <L 209>
                            var_361 = wp::dot(var_359, var_dir);
                            // if dist > max_dist:                                            <L 210>
                            var_362 = (var_361 > var_349);
                            if (var_362) {
                                // max_dist = dist                                            <L 211>
                                var_363 = wp::copy(var_361);
                                // sp.point = vert                                            <L 212>
                                var_0.point = var_359;
                            }
                            var_364 = wp::where(var_362, var_363, var_349);
                            // vert = geom.polyvert[i]                                        <L 208>
                            var_366 = &((var_geom).polyvert);
                            var_368 = wp::load(var_366);
                            var_367 = wp::extract(var_368, var_365);
                            // dist = wp.dot(vert, dir)                                       <L 209>
                            var_369 = wp::dot(var_367, var_dir);
                            // if dist > max_dist:                                            <L 210>
                            var_370 = (var_369 > var_364);
                            if (var_370) {
                                // max_dist = dist                                            <L 211>
                                var_371 = wp::copy(var_369);
                                // sp.point = vert                                            <L 212>
                                var_0.point = var_367;
                            }
                            var_372 = wp::where(var_370, var_371, var_364);
                            // vert = geom.polyvert[i]                                        <L 208>
                            var_374 = &((var_geom).polyvert);
                            var_376 = wp::load(var_374);
                            var_375 = wp::extract(var_376, var_373);
                            // dist = wp.dot(vert, dir)                                       <L 209>
                            var_377 = wp::dot(var_375, var_dir);
                            // if dist > max_dist:                                            <L 210>
                            var_378 = (var_377 > var_372);
                            if (var_378) {
                                // max_dist = dist                                            <L 211>
                                var_379 = wp::copy(var_377);
                                // sp.point = vert                                            <L 212>
                                var_0.point = var_375;
                            }
                            var_380 = wp::where(var_378, var_379, var_372);
                            // vert = geom.polyvert[i]                                        <L 208>
                            var_382 = &((var_geom).polyvert);
                            var_384 = wp::load(var_382);
                            var_383 = wp::extract(var_384, var_381);
                            // dist = wp.dot(vert, dir)                                       <L 209>
                            var_385 = wp::dot(var_383, var_dir);
                            // if dist > max_dist:                                            <L 210>
                            var_386 = (var_385 > var_380);
                            if (var_386) {
                                // max_dist = dist                                            <L 211>
                                var_387 = wp::copy(var_385);
                                // sp.point = vert                                            <L 212>
                                var_0.point = var_383;
                            }
                            var_388 = wp::where(var_386, var_387, var_380);
                            // vert = geom.polyvert[i]                                        <L 208>
                            var_390 = &((var_geom).polyvert);
                            var_392 = wp::load(var_390);
                            var_391 = wp::extract(var_392, var_389);
                            // dist = wp.dot(vert, dir)                                       <L 209>
                            var_393 = wp::dot(var_391, var_dir);
                            // if dist > max_dist:                                            <L 210>
                            var_394 = (var_393 > var_388);
                            if (var_394) {
                                // max_dist = dist                                            <L 211>
                                var_395 = wp::copy(var_393);
                                // sp.point = vert                                            <L 212>
                                var_0.point = var_391;
                            }
                            var_396 = wp::where(var_394, var_395, var_388);
                            // vert = geom.polyvert[i]                                        <L 208>
                            var_398 = &((var_geom).polyvert);
                            var_400 = wp::load(var_398);
                            var_399 = wp::extract(var_400, var_397);
                            // dist = wp.dot(vert, dir)                                       <L 209>
                            var_401 = wp::dot(var_399, var_dir);
                            // if dist > max_dist:                                            <L 210>
                            var_402 = (var_401 > var_396);
                            if (var_402) {
                                // max_dist = dist                                            <L 211>
                                var_403 = wp::copy(var_401);
                                // sp.point = vert                                            <L 212>
                                var_0.point = var_399;
                            }
                            var_404 = wp::where(var_402, var_403, var_396);
                        }
                        else {
                            // elif geomtype == GeomType.TRIANGLE:                            <L 213>
                            var_406 = (var_geomtype == var_405);
                            if (var_406) {
                                // t1 = geom.rot[0, :]                                        <L 214>
                                var_407 = &((var_geom).rot);
                                var_409 = wp::slice_t(var_410, var_411, var_412);
                                var_414 = wp::load(var_407);
                                var_413 = wp::extract<3>(var_414, var_408, var_409);
                                // t2 = geom.rot[1, :]                                        <L 215>
                                var_415 = &((var_geom).rot);
                                var_417 = wp::slice_t(var_418, var_419, var_420);
                                var_422 = wp::load(var_415);
                                var_421 = wp::extract<3>(var_422, var_416, var_417);
                                // t3 = geom.rot[2, :]                                        <L 216>
                                var_423 = &((var_geom).rot);
                                var_425 = wp::slice_t(var_426, var_427, var_428);
                                var_430 = wp::load(var_423);
                                var_429 = wp::extract<3>(var_430, var_424, var_425);
                                // d1 = wp.dot(t1, dir)                                       <L 217>
                                var_431 = wp::dot(var_413, var_dir);
                                // d2 = wp.dot(t2, dir)                                       <L 218>
                                var_432 = wp::dot(var_421, var_dir);
                                // d3 = wp.dot(t3, dir)                                       <L 219>
                                var_433 = wp::dot(var_429, var_dir);
                                // if d1 > d2 and d1 > d3:                                    <L 220>
                                var_435 = (var_431 > var_432);
                                var_434 = var_435;
                                if (var_434) {
                                    var_436 = (var_431 > var_433);
                                    var_434 = var_434 && var_436;
                                }
                                if (var_434) {
                                    // sp.point = t1                                          <L 221>
                                    var_0.point = var_413;
                                }
                                else {
                                    // elif d2 > d3:                                          <L 222>
                                    var_437 = (var_432 > var_433);
                                    if (var_437) {
                                        // sp.point = t2                                      <L 223>
                                        var_0.point = var_421;
                                    }
                                    else {
                                        // sp.point = t3                                      <L 225>
                                        var_0.point = var_429;
                                    }
                                }
                            }
                            else {
                                // elif geomtype == GeomType.FLEX:                            <L 226>
                                var_439 = (var_geomtype == var_438);
                                if (var_439) {
                                    // p0 = geom.polyvert[0]                                  <L 227>
                                    var_440 = &((var_geom).polyvert);
                                    var_443 = wp::load(var_440);
                                    var_442 = wp::extract(var_443, var_441);
                                    // p1 = geom.polyvert[1]                                  <L 228>
                                    var_444 = &((var_geom).polyvert);
                                    var_447 = wp::load(var_444);
                                    var_446 = wp::extract(var_447, var_445);
                                    // p2 = geom.polyvert[2]                                  <L 229>
                                    var_448 = &((var_geom).polyvert);
                                    var_451 = wp::load(var_448);
                                    var_450 = wp::extract(var_451, var_449);
                                    // p3 = geom.polyvert[3]                                  <L 230>
                                    var_452 = &((var_geom).polyvert);
                                    var_455 = wp::load(var_452);
                                    var_454 = wp::extract(var_455, var_453);
                                    // d0 = wp.dot(p0, dir)                                   <L 231>
                                    var_456 = wp::dot(var_442, var_dir);
                                    // d1 = wp.dot(p1, dir)                                   <L 232>
                                    var_457 = wp::dot(var_446, var_dir);
                                    // d2 = wp.dot(p2, dir)                                   <L 233>
                                    var_458 = wp::dot(var_450, var_dir);
                                    // d3 = wp.dot(p3, dir)                                   <L 234>
                                    var_459 = wp::dot(var_454, var_dir);
                                    // if d0 > d1 and d0 > d2 and d0 > d3:                    <L 235>
                                    var_461 = (var_456 > var_457);
                                    var_460 = var_461;
                                    if (var_460) {
                                        var_462 = (var_456 > var_458);
                                        var_460 = var_460 && var_462;
                                    }
                                    if (var_460) {
                                        var_463 = (var_456 > var_459);
                                        var_460 = var_460 && var_463;
                                    }
                                    if (var_460) {
                                        // sp.point = p0                                      <L 236>
                                        var_0.point = var_442;
                                    }
                                    else {
                                        // elif d1 > d2 and d1 > d3:                          <L 237>
                                        var_465 = (var_457 > var_458);
                                        var_464 = var_465;
                                        if (var_464) {
                                            var_466 = (var_457 > var_459);
                                            var_464 = var_464 && var_466;
                                        }
                                        if (var_464) {
                                            // sp.point = p1                                  <L 238>
                                            var_0.point = var_446;
                                        }
                                        else {
                                            // elif d2 > d3:                                  <L 239>
                                            var_467 = (var_458 > var_459);
                                            if (var_467) {
                                                // sp.point = p2                              <L 240>
                                                var_0.point = var_450;
                                            }
                                            else {
                                                // sp.point = p3                              <L 242>
                                                var_0.point = var_454;
                                            }
                                        }
                                    }
                                }
                            }
                            var_468 = wp::where(var_406, var_431, var_457);
                            var_469 = wp::where(var_406, var_432, var_458);
                            var_470 = wp::where(var_406, var_433, var_459);
                        }
                    }
                    var_471 = wp::where(var_160, var_161, var_348);
                    var_472 = wp::where(var_160, var_335, var_404);
                    var_473 = wp::where(var_160, var_336, var_397);
                    var_474 = wp::where(var_160, var_206, var_399);
                    var_475 = wp::where(var_160, var_337, var_401);
                }
            }
            var_476 = wp::where(var_84, var_90, var_103);
        }
        var_477 = wp::where(var_62, var_67, var_476);
    }
    var_478 = wp::where(var_23, var_26, var_477);
    // if geom.margin > 0.0:                                                                  <L 244>
    var_479 = &((var_geom).margin);
    var_482 = wp::load(var_479);
    var_481 = (var_482 > var_480);
    if (var_481) {
        // sp.point += dir * (0.5 * geom.margin)                                              <L 245>
        var_483 = &((var_0).point);
        var_485 = &((var_geom).margin);
        var_487 = wp::load(var_485);
        var_486 = wp::mul(var_484, var_487);
        var_488 = wp::mul(var_dir, var_486);
        var_490 = wp::load(var_483);
        var_489 = wp::add(var_490, var_488);
        var_0.point = var_489;
    }
    // return sp                                                                              <L 246>
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_convex.py:62
static void _hfield_filter_0(
    wp::array_t<wp::int32> var_geom_type,
    wp::array_t<wp::int32> var_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size,
    wp::array_t<wp::float32> var_geom_rbound,
    wp::array_t<wp::float32> var_geom_margin,
    wp::array_t<wp::int32> var_mesh_vertadr,
    wp::array_t<wp::int32> var_mesh_vertnum,
    wp::array_t<wp::int32> var_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert,
    wp::array_t<wp::int32> var_mesh_graph,
    wp::array_t<wp::vec_t<4, wp::float32>> var_hfield_size,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in,
    wp::int32 var_worldid,
    wp::int32 var_g1,
    wp::int32 var_g2,
    bool & ret_0,
    wp::float32 & ret_1,
    wp::float32 & ret_2,
    wp::float32 & ret_3,
    wp::float32 & ret_4,
    wp::float32 & ret_5,
    wp::float32 & ret_6)
{
    //---------
    // primal vars
    wp::shape_t* var_0;
    const wp::int32 var_1 = 0;
    wp::int32 var_2;
    wp::shape_t var_3;
    wp::int32 var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    const wp::int32 var_7 = 2;
    wp::int32 var_8;
    wp::vec_t<4, wp::float32>* var_9;
    wp::vec_t<4, wp::float32> var_10;
    const wp::int32 var_11 = 1;
    wp::vec_t<4, wp::float32> var_12;
    wp::shape_t* var_13;
    const wp::int32 var_14 = 0;
    wp::int32 var_15;
    wp::shape_t var_16;
    wp::int32 var_17;
    wp::shape_t* var_18;
    const wp::int32 var_19 = 0;
    wp::int32 var_20;
    wp::shape_t var_21;
    wp::int32 var_22;
    wp::shape_t* var_23;
    const wp::int32 var_24 = 0;
    wp::int32 var_25;
    wp::shape_t var_26;
    wp::int32 var_27;
    wp::vec_t<3, wp::float32>* var_28;
    wp::vec_t<3, wp::float32> var_29;
    const wp::int32 var_30 = 2;
    wp::vec_t<3, wp::float32> var_31;
    wp::mat_t<3, 3, wp::float32>* var_32;
    wp::mat_t<3, 3, wp::float32> var_33;
    const wp::int32 var_34 = 2;
    wp::mat_t<3, 3, wp::float32> var_35;
    wp::mat_t<3, 3, wp::float32> var_36;
    wp::vec_t<3, wp::float32>* var_37;
    wp::vec_t<3, wp::float32> var_38;
    const wp::int32 var_39 = 2;
    wp::vec_t<3, wp::float32> var_40;
    wp::vec_t<3, wp::float32> var_41;
    wp::vec_t<3, wp::float32> var_42;
    wp::float32* var_43;
    wp::float32 var_44;
    const wp::int32 var_45 = 2;
    wp::float32 var_46;
    wp::float32* var_47;
    wp::float32* var_48;
    wp::float32 var_49;
    const wp::int32 var_50 = 2;
    wp::float32 var_51;
    const wp::int32 var_52 = 2;
    wp::float32 var_53;
    const wp::int32 var_54 = 0;
    bool var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::float32 var_59;
    bool var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    bool var_66;
    const bool var_67 = true;
    const wp::float32 var_68 = 10000000000.0;
    const wp::int32 var_69 = 1;
    bool var_70;
    wp::float32 var_71;
    wp::float32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    bool var_75;
    wp::float32 var_76;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    bool var_81;
    const bool var_82 = true;
    const wp::int32 var_83 = 2;
    wp::float32 var_84;
    const wp::int32 var_85 = 2;
    wp::float32 var_86;
    wp::float32 var_87;
    wp::float32 var_88;
    bool var_89;
    const bool var_90 = true;
    const wp::int32 var_91 = 3;
    wp::float32 var_92;
    wp::float32 var_93;
    const wp::int32 var_94 = 2;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    bool var_98;
    const bool var_99 = true;
    wp::mat_t<3, 3, wp::float32>* var_100;
    wp::mat_t<3, 3, wp::float32> var_101;
    const wp::int32 var_102 = 2;
    wp::mat_t<3, 3, wp::float32> var_103;
    wp::mat_t<3, 3, wp::float32> var_104;
    Geom_4022bfa7 var_105;
    wp::vec_t<3, wp::float32>* var_106;
    wp::vec_t<3, wp::float32> var_107;
    const wp::int32 var_108 = 2;
    wp::vec_t<3, wp::float32> var_109;
    const wp::float32 var_110 = 0.0;
    const wp::int32 var_111 = -1;
    wp::int32* var_112;
    wp::int32 var_113;
    const wp::int32 var_114 = 1;
    wp::int32 var_115;
    const wp::int32 var_116 = 7;
    bool var_117;
    wp::int32* var_118;
    wp::int32 var_119;
    const wp::int32 var_120 = 2;
    wp::int32 var_121;
    const wp::int32 var_122 = 0;
    bool var_123;
    wp::int32* var_124;
    const wp::int32 var_125 = -1;
    wp::int32 var_126;
    const wp::int32 var_127 = 1;
    wp::int32 var_128;
    const wp::int32 var_129 = 0;
    bool var_130;
    wp::int32* var_131;
    const wp::int32 var_132 = -1;
    wp::int32 var_133;
    const wp::int32 var_134 = 1;
    wp::int32 var_135;
    const wp::int32 var_136 = 0;
    bool var_137;
    wp::int32* var_138;
    const wp::int32 var_139 = -1;
    wp::int32 var_140;
    const wp::int32 var_141 = 1;
    wp::int32 var_142;
    const wp::float32 var_143 = 1.0;
    const wp::float32 var_144 = 0.0;
    const wp::float32 var_145 = 0.0;
    wp::vec_t<3, wp::float32> var_146;
    SupportPoint_e82efc60 var_147;
    wp::vec_t<3, wp::float32>* var_148;
    const wp::int32 var_149 = 0;
    wp::float32 var_150;
    wp::vec_t<3, wp::float32> var_151;
    const wp::float32 var_152 = -1.0;
    const wp::float32 var_153 = 0.0;
    const wp::float32 var_154 = 0.0;
    wp::vec_t<3, wp::float32> var_155;
    SupportPoint_e82efc60 var_156;
    wp::vec_t<3, wp::float32>* var_157;
    const wp::int32 var_158 = 0;
    wp::float32 var_159;
    wp::vec_t<3, wp::float32> var_160;
    const wp::float32 var_161 = 0.0;
    const wp::float32 var_162 = 1.0;
    const wp::float32 var_163 = 0.0;
    wp::vec_t<3, wp::float32> var_164;
    SupportPoint_e82efc60 var_165;
    wp::vec_t<3, wp::float32>* var_166;
    const wp::int32 var_167 = 1;
    wp::float32 var_168;
    wp::vec_t<3, wp::float32> var_169;
    const wp::float32 var_170 = 0.0;
    const wp::float32 var_171 = -1.0;
    const wp::float32 var_172 = 0.0;
    wp::vec_t<3, wp::float32> var_173;
    SupportPoint_e82efc60 var_174;
    wp::vec_t<3, wp::float32>* var_175;
    const wp::int32 var_176 = 1;
    wp::float32 var_177;
    wp::vec_t<3, wp::float32> var_178;
    const wp::float32 var_179 = 0.0;
    const wp::float32 var_180 = 0.0;
    const wp::float32 var_181 = 1.0;
    wp::vec_t<3, wp::float32> var_182;
    SupportPoint_e82efc60 var_183;
    wp::vec_t<3, wp::float32>* var_184;
    const wp::int32 var_185 = 2;
    wp::float32 var_186;
    wp::vec_t<3, wp::float32> var_187;
    const wp::float32 var_188 = 0.0;
    const wp::float32 var_189 = 0.0;
    const wp::float32 var_190 = -1.0;
    wp::vec_t<3, wp::float32> var_191;
    SupportPoint_e82efc60 var_192;
    wp::vec_t<3, wp::float32>* var_193;
    const wp::int32 var_194 = 2;
    wp::float32 var_195;
    wp::vec_t<3, wp::float32> var_196;
    bool var_197;
    wp::float32 var_198;
    const wp::int32 var_199 = 0;
    wp::float32 var_200;
    bool var_201;
    wp::float32 var_202;
    const wp::int32 var_203 = 0;
    wp::float32 var_204;
    wp::float32 var_205;
    bool var_206;
    wp::float32 var_207;
    const wp::int32 var_208 = 1;
    wp::float32 var_209;
    bool var_210;
    wp::float32 var_211;
    const wp::int32 var_212 = 1;
    wp::float32 var_213;
    wp::float32 var_214;
    bool var_215;
    wp::float32 var_216;
    const wp::int32 var_217 = 2;
    wp::float32 var_218;
    bool var_219;
    wp::float32 var_220;
    const wp::int32 var_221 = 3;
    wp::float32 var_222;
    wp::float32 var_223;
    bool var_224;
    const bool var_225 = true;
    const bool var_226 = false;
    //---------
    // forward
    // def _hfield_filter(                                                                    <L 63>
    // dataid_setid = worldid % geom_dataid.shape[0]                                          <L 89>
    var_0 = &(var_geom_dataid.shape);
    var_3 = wp::load(var_0);
    var_2 = wp::extract(var_3, var_1);
    var_4 = wp::mod(var_worldid, var_2);
    // hfdataid = geom_dataid[dataid_setid, g1]                                               <L 90>
    var_5 = wp::address(var_geom_dataid, var_4, var_g1);
    var_8 = wp::load(var_5, var_geom_dataid, var_7);
    var_6 = wp::copy(var_8);
    // size1 = hfield_size[hfdataid]                                                          <L 91>
    var_9 = wp::address(var_hfield_size, var_6);
    var_12 = wp::load(var_9, var_hfield_size, var_11);
    var_10 = wp::copy(var_12);
    // rbound_id = worldid % geom_rbound.shape[0]                                             <L 94>
    var_13 = &(var_geom_rbound.shape);
    var_16 = wp::load(var_13);
    var_15 = wp::extract(var_16, var_14);
    var_17 = wp::mod(var_worldid, var_15);
    // margin_id = worldid % geom_margin.shape[0]                                             <L 95>
    var_18 = &(var_geom_margin.shape);
    var_21 = wp::load(var_18);
    var_20 = wp::extract(var_21, var_19);
    var_22 = wp::mod(var_worldid, var_20);
    // size_id = worldid % geom_size.shape[0]                                                 <L 96>
    var_23 = &(var_geom_size.shape);
    var_26 = wp::load(var_23);
    var_25 = wp::extract(var_26, var_24);
    var_27 = wp::mod(var_worldid, var_25);
    // pos1 = geom_xpos_in[worldid, g1]                                                       <L 98>
    var_28 = wp::address(var_geom_xpos_in, var_worldid, var_g1);
    var_31 = wp::load(var_28, var_geom_xpos_in, var_30);
    var_29 = wp::copy(var_31);
    // mat1 = geom_xmat_in[worldid, g1]                                                       <L 99>
    var_32 = wp::address(var_geom_xmat_in, var_worldid, var_g1);
    var_35 = wp::load(var_32, var_geom_xmat_in, var_34);
    var_33 = wp::copy(var_35);
    // mat1T = wp.transpose(mat1)                                                             <L 100>
    var_36 = wp::transpose(var_33);
    // pos2 = geom_xpos_in[worldid, g2]                                                       <L 101>
    var_37 = wp::address(var_geom_xpos_in, var_worldid, var_g2);
    var_40 = wp::load(var_37, var_geom_xpos_in, var_39);
    var_38 = wp::copy(var_40);
    // pos = mat1T @ (pos2 - pos1)                                                            <L 102>
    var_41 = wp::sub(var_38, var_29);
    var_42 = wp::mul(var_36, var_41);
    // r2 = geom_rbound[rbound_id, g2]                                                        <L 103>
    var_43 = wp::address(var_geom_rbound, var_17, var_g2);
    var_46 = wp::load(var_43, var_geom_rbound, var_45);
    var_44 = wp::copy(var_46);
    // margin = geom_margin[margin_id, g1] + geom_margin[margin_id, g2]                       <L 106>
    var_47 = wp::address(var_geom_margin, var_22, var_g1);
    var_48 = wp::address(var_geom_margin, var_22, var_g2);
    var_51 = wp::load(var_47, var_geom_margin, var_50);
    var_53 = wp::load(var_48, var_geom_margin, var_52);
    var_49 = wp::add(var_51, var_53);
    // for i in range(2):                                                                     <L 109>
    // if (size1[i] < pos[i] - r2 - margin) or (-size1[i] > pos[i] + r2 + margin):            <L 110>
    var_56 = wp::extract(var_10, var_54);
    var_57 = wp::extract(var_42, var_54);
    var_58 = wp::sub(var_57, var_44);
    var_59 = wp::sub(var_58, var_49);
    var_60 = (var_56 < var_59);
    var_55 = var_60;
    if (!var_55) {
        var_61 = wp::extract(var_10, var_54);
        var_62 = wp::neg(var_61);
        var_63 = wp::extract(var_42, var_54);
        var_64 = wp::add(var_63, var_44);
        var_65 = wp::add(var_64, var_49);
        var_66 = (var_62 > var_65);
        var_55 = var_55 || var_66;
    }
    if (var_55) {
        // return True, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL       <L 111>
        ret_0 = var_67;
        ret_1 = var_68;
        ret_2 = var_68;
        ret_3 = var_68;
        ret_4 = var_68;
        ret_5 = var_68;
        ret_6 = var_68;
        return;
    }
    // if (size1[i] < pos[i] - r2 - margin) or (-size1[i] > pos[i] + r2 + margin):            <L 110>
    var_71 = wp::extract(var_10, var_69);
    var_72 = wp::extract(var_42, var_69);
    var_73 = wp::sub(var_72, var_44);
    var_74 = wp::sub(var_73, var_49);
    var_75 = (var_71 < var_74);
    var_70 = var_75;
    if (!var_70) {
        var_76 = wp::extract(var_10, var_69);
        var_77 = wp::neg(var_76);
        var_78 = wp::extract(var_42, var_69);
        var_79 = wp::add(var_78, var_44);
        var_80 = wp::add(var_79, var_49);
        var_81 = (var_77 > var_80);
        var_70 = var_70 || var_81;
    }
    if (var_70) {
        // return True, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL       <L 111>
        ret_0 = var_82;
        ret_1 = var_68;
        ret_2 = var_68;
        ret_3 = var_68;
        ret_4 = var_68;
        ret_5 = var_68;
        ret_6 = var_68;
        return;
    }
    // if size1[2] < pos[2] - r2 - margin:  # up                                              <L 114>
    var_84 = wp::extract(var_10, var_83);
    var_86 = wp::extract(var_42, var_85);
    var_87 = wp::sub(var_86, var_44);
    var_88 = wp::sub(var_87, var_49);
    var_89 = (var_84 < var_88);
    if (var_89) {
        // return True, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL       <L 115>
        ret_0 = var_90;
        ret_1 = var_68;
        ret_2 = var_68;
        ret_3 = var_68;
        ret_4 = var_68;
        ret_5 = var_68;
        ret_6 = var_68;
        return;
    }
    // if -size1[3] > pos[2] + r2 + margin:  # down                                           <L 117>
    var_92 = wp::extract(var_10, var_91);
    var_93 = wp::neg(var_92);
    var_95 = wp::extract(var_42, var_94);
    var_96 = wp::add(var_95, var_44);
    var_97 = wp::add(var_96, var_49);
    var_98 = (var_93 > var_97);
    if (var_98) {
        // return True, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL       <L 118>
        ret_0 = var_99;
        ret_1 = var_68;
        ret_2 = var_68;
        ret_3 = var_68;
        ret_4 = var_68;
        ret_5 = var_68;
        ret_6 = var_68;
        return;
    }
    // mat2 = geom_xmat_in[worldid, g2]                                                       <L 120>
    var_100 = wp::address(var_geom_xmat_in, var_worldid, var_g2);
    var_103 = wp::load(var_100, var_geom_xmat_in, var_102);
    var_101 = wp::copy(var_103);
    // mat = mat1T @ mat2                                                                     <L 121>
    var_104 = wp::mul(var_36, var_101);
    // geom2 = Geom()                                                                         <L 124>
    var_105 = Geom_4022bfa7();
    // geom2.pos = pos                                                                        <L 125>
    var_105.pos = var_42;
    // geom2.rot = mat                                                                        <L 126>
    var_105.rot = var_104;
    // geom2.size = geom_size[size_id, g2]                                                    <L 127>
    var_106 = wp::address(var_geom_size, var_27, var_g2);
    var_109 = wp::load(var_106, var_geom_size, var_108);
    var_107 = wp::copy(var_109);
    var_105.size = var_107;
    // geom2.margin = 0.0  # margin handled separately                                        <L 128>
    var_105.margin = var_110;
    // geom2.index = -1                                                                       <L 129>
    var_105.index = var_111;
    // geomtype2 = geom_type[g2]                                                              <L 131>
    var_112 = wp::address(var_geom_type, var_g2);
    var_115 = wp::load(var_112, var_geom_type, var_114);
    var_113 = wp::copy(var_115);
    // if geomtype2 == GeomType.MESH:                                                         <L 134>
    var_117 = (var_113 == var_116);
    if (var_117) {
        // dataid = geom_dataid[dataid_setid, g2]                                             <L 135>
        var_118 = wp::address(var_geom_dataid, var_4, var_g2);
        var_121 = wp::load(var_118, var_geom_dataid, var_120);
        var_119 = wp::copy(var_121);
        // geom2.vertadr = wp.where(dataid >= 0, mesh_vertadr[dataid], -1)                    <L 136>
        var_123 = (var_119 >= var_122);
        var_124 = wp::address(var_mesh_vertadr, var_119);
        var_128 = wp::load(var_124, var_mesh_vertadr, var_127);
        var_126 = wp::where(var_123, var_128, var_125);
        var_105.vertadr = var_126;
        // geom2.vertnum = wp.where(dataid >= 0, mesh_vertnum[dataid], -1)                    <L 137>
        var_130 = (var_119 >= var_129);
        var_131 = wp::address(var_mesh_vertnum, var_119);
        var_135 = wp::load(var_131, var_mesh_vertnum, var_134);
        var_133 = wp::where(var_130, var_135, var_132);
        var_105.vertnum = var_133;
        // geom2.graphadr = wp.where(dataid >= 0, mesh_graphadr[dataid], -1)                  <L 138>
        var_137 = (var_119 >= var_136);
        var_138 = wp::address(var_mesh_graphadr, var_119);
        var_142 = wp::load(var_138, var_mesh_graphadr, var_141);
        var_140 = wp::where(var_137, var_142, var_139);
        var_105.graphadr = var_140;
        // geom2.vert = mesh_vert                                                             <L 139>
        var_105.vert = var_mesh_vert;
        // geom2.graph = mesh_graph                                                           <L 140>
        var_105.graph = var_mesh_graph;
    }
    // xmax = support(geom2, geomtype2, wp.vec3(1.0, 0.0, 0.0)).point[0]                      <L 143>
    var_146 = wp::vec_t<3, wp::float32>(var_143, var_144, var_145);
    var_147 = support_0(var_105, var_113, var_146);
    var_148 = &(var_147.point);
    var_151 = wp::load(var_148);
    var_150 = wp::extract(var_151, var_149);
    // xmin = support(geom2, geomtype2, wp.vec3(-1.0, 0.0, 0.0)).point[0]                     <L 144>
    var_155 = wp::vec_t<3, wp::float32>(var_152, var_153, var_154);
    var_156 = support_0(var_105, var_113, var_155);
    var_157 = &(var_156.point);
    var_160 = wp::load(var_157);
    var_159 = wp::extract(var_160, var_158);
    // ymax = support(geom2, geomtype2, wp.vec3(0.0, 1.0, 0.0)).point[1]                      <L 145>
    var_164 = wp::vec_t<3, wp::float32>(var_161, var_162, var_163);
    var_165 = support_0(var_105, var_113, var_164);
    var_166 = &(var_165.point);
    var_169 = wp::load(var_166);
    var_168 = wp::extract(var_169, var_167);
    // ymin = support(geom2, geomtype2, wp.vec3(0.0, -1.0, 0.0)).point[1]                     <L 146>
    var_173 = wp::vec_t<3, wp::float32>(var_170, var_171, var_172);
    var_174 = support_0(var_105, var_113, var_173);
    var_175 = &(var_174.point);
    var_178 = wp::load(var_175);
    var_177 = wp::extract(var_178, var_176);
    // zmax = support(geom2, geomtype2, wp.vec3(0.0, 0.0, 1.0)).point[2]                      <L 147>
    var_182 = wp::vec_t<3, wp::float32>(var_179, var_180, var_181);
    var_183 = support_0(var_105, var_113, var_182);
    var_184 = &(var_183.point);
    var_187 = wp::load(var_184);
    var_186 = wp::extract(var_187, var_185);
    // zmin = support(geom2, geomtype2, wp.vec3(0.0, 0.0, -1.0)).point[2]                     <L 148>
    var_191 = wp::vec_t<3, wp::float32>(var_188, var_189, var_190);
    var_192 = support_0(var_105, var_113, var_191);
    var_193 = &(var_192.point);
    var_196 = wp::load(var_193);
    var_195 = wp::extract(var_196, var_194);
    // if (                                                                                   <L 151>
    // (xmin - margin > size1[0])                                                             <L 152>
    var_198 = wp::sub(var_159, var_49);
    var_200 = wp::extract(var_10, var_199);
    var_201 = (var_198 > var_200);
    var_197 = var_201;
    if (!var_197) {
        // or (xmax + margin < -size1[0])                                                     <L 153>
        var_202 = wp::add(var_150, var_49);
        var_204 = wp::extract(var_10, var_203);
        var_205 = wp::neg(var_204);
        var_206 = (var_202 < var_205);
        var_197 = var_197 || var_206;
    }
    if (!var_197) {
        // or (ymin - margin > size1[1])                                                      <L 154>
        var_207 = wp::sub(var_177, var_49);
        var_209 = wp::extract(var_10, var_208);
        var_210 = (var_207 > var_209);
        var_197 = var_197 || var_210;
    }
    if (!var_197) {
        // or (ymax + margin < -size1[1])                                                     <L 155>
        var_211 = wp::add(var_168, var_49);
        var_213 = wp::extract(var_10, var_212);
        var_214 = wp::neg(var_213);
        var_215 = (var_211 < var_214);
        var_197 = var_197 || var_215;
    }
    if (!var_197) {
        // or (zmin - margin > size1[2])                                                      <L 156>
        var_216 = wp::sub(var_195, var_49);
        var_218 = wp::extract(var_10, var_217);
        var_219 = (var_216 > var_218);
        var_197 = var_197 || var_219;
    }
    if (!var_197) {
        // or (zmax + margin < -size1[3])                                                     <L 157>
        var_220 = wp::add(var_186, var_49);
        var_222 = wp::extract(var_10, var_221);
        var_223 = wp::neg(var_222);
        var_224 = (var_220 < var_223);
        var_197 = var_197 || var_224;
    }
    if (var_197) {
        // return True, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL       <L 159>
        ret_0 = var_225;
        ret_1 = var_68;
        ret_2 = var_68;
        ret_3 = var_68;
        ret_4 = var_68;
        ret_5 = var_68;
        ret_6 = var_68;
        return;
    }
    else {
        // return False, xmin, xmax, ymin, ymax, zmin, zmax                                   <L 161>
        ret_0 = var_226;
        ret_1 = var_159;
        ret_2 = var_150;
        ret_3 = var_177;
        ret_4 = var_168;
        ret_5 = var_195;
        ret_6 = var_186;
        return;
    }
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:294
static void contact_margin_gap_0(
    wp::array_t<wp::float32> var_geom_margin,
    wp::array_t<wp::float32> var_geom_gap,
    wp::array_t<wp::float32> var_pair_margin,
    wp::array_t<wp::float32> var_pair_gap,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_pairid,
    wp::int32 var_worldid,
    wp::float32 & ret_0,
    wp::float32 & ret_1)
{
    //---------
    // primal vars
    const wp::int32 var_0 = -1;
    bool var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 0;
    wp::int32 var_4;
    wp::shape_t var_5;
    wp::int32 var_6;
    wp::float32* var_7;
    wp::float32 var_8;
    const wp::int32 var_9 = 2;
    wp::float32 var_10;
    wp::shape_t* var_11;
    const wp::int32 var_12 = 0;
    wp::int32 var_13;
    wp::shape_t var_14;
    wp::int32 var_15;
    wp::float32* var_16;
    wp::float32 var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    const wp::int32 var_20 = 0;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::shape_t* var_24;
    const wp::int32 var_25 = 0;
    wp::int32 var_26;
    wp::shape_t var_27;
    wp::int32 var_28;
    wp::shape_t* var_29;
    const wp::int32 var_30 = 0;
    wp::int32 var_31;
    wp::shape_t var_32;
    wp::int32 var_33;
    wp::float32* var_34;
    wp::float32* var_35;
    wp::float32 var_36;
    const wp::int32 var_37 = 2;
    wp::float32 var_38;
    const wp::int32 var_39 = 2;
    wp::float32 var_40;
    wp::float32* var_41;
    wp::float32* var_42;
    wp::float32 var_43;
    const wp::int32 var_44 = 2;
    wp::float32 var_45;
    const wp::int32 var_46 = 2;
    wp::float32 var_47;
    wp::float32 var_48;
    wp::float32 var_49;
    //---------
    // forward
    // def contact_margin_gap(                                                                <L 295>
    // if pairid > -1:                                                                        <L 306>
    var_1 = (var_pairid > var_0);
    if (var_1) {
        // margin = pair_margin[worldid % pair_margin.shape[0], pairid]                       <L 307>
        var_2 = &(var_pair_margin.shape);
        var_5 = wp::load(var_2);
        var_4 = wp::extract(var_5, var_3);
        var_6 = wp::mod(var_worldid, var_4);
        var_7 = wp::address(var_pair_margin, var_6, var_pairid);
        var_10 = wp::load(var_7, var_pair_margin, var_9);
        var_8 = wp::copy(var_10);
        // gap = pair_gap[worldid % pair_gap.shape[0], pairid]                                <L 308>
        var_11 = &(var_pair_gap.shape);
        var_14 = wp::load(var_11);
        var_13 = wp::extract(var_14, var_12);
        var_15 = wp::mod(var_worldid, var_13);
        var_16 = wp::address(var_pair_gap, var_15, var_pairid);
        var_19 = wp::load(var_16, var_pair_gap, var_18);
        var_17 = wp::copy(var_19);
    }
    else {
        // g1 = geoms[0]                                                                      <L 310>
        var_21 = wp::extract(var_geoms, var_20);
        // g2 = geoms[1]                                                                      <L 311>
        var_23 = wp::extract(var_geoms, var_22);
        // margin_id = worldid % geom_margin.shape[0]                                         <L 312>
        var_24 = &(var_geom_margin.shape);
        var_27 = wp::load(var_24);
        var_26 = wp::extract(var_27, var_25);
        var_28 = wp::mod(var_worldid, var_26);
        // gap_id = worldid % geom_gap.shape[0]                                               <L 313>
        var_29 = &(var_geom_gap.shape);
        var_32 = wp::load(var_29);
        var_31 = wp::extract(var_32, var_30);
        var_33 = wp::mod(var_worldid, var_31);
        // margin = geom_margin[margin_id, g1] + geom_margin[margin_id, g2]                   <L 314>
        var_34 = wp::address(var_geom_margin, var_28, var_21);
        var_35 = wp::address(var_geom_margin, var_28, var_23);
        var_38 = wp::load(var_34, var_geom_margin, var_37);
        var_40 = wp::load(var_35, var_geom_margin, var_39);
        var_36 = wp::add(var_38, var_40);
        // gap = geom_gap[gap_id, g1] + geom_gap[gap_id, g2]                                  <L 315>
        var_41 = wp::address(var_geom_gap, var_33, var_21);
        var_42 = wp::address(var_geom_gap, var_33, var_23);
        var_45 = wp::load(var_41, var_geom_gap, var_44);
        var_47 = wp::load(var_42, var_geom_gap, var_46);
        var_43 = wp::add(var_45, var_47);
    }
    var_48 = wp::where(var_1, var_8, var_36);
    var_49 = wp::where(var_1, var_17, var_43);
    // return margin, gap                                                                     <L 317>
    ret_0 = var_48;
    ret_1 = var_49;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static wp::float32 safe_div_0(
    wp::float32 var_x,
    wp::float32 var_y)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    bool var_1;
    const wp::float32 var_2 = 1e-15;
    const wp::float32 var_3 = 1e-15;
    wp::float32 var_4;
    wp::float32 var_5;
    //---------
    // forward
    // def safe_div(x: Any, y: Any) -> Any:                                                   <L 1>
    // return x / wp.where(y != 0.0, y, types.MJ_MINVAL)                                      <L 2>
    var_1 = (var_y != var_0);
    var_4 = wp::where(var_1, var_y, var_3);
    var_5 = wp::div(var_x, var_4);
    return var_5;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:320
static void contact_material_params_0(
    wp::array_t<wp::int32> var_geom_condim,
    wp::array_t<wp::int32> var_geom_priority,
    wp::array_t<wp::float32> var_geom_solmix,
    wp::array_t<wp::vec_t<2, wp::float32>> var_geom_solref,
    wp::array_t<wp::vec_t<5, wp::float32>> var_geom_solimp,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_friction,
    wp::array_t<wp::float32> var_geom_adhesion,
    wp::array_t<wp::int32> var_pair_dim,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solref,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solreffriction,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_solimp,
    wp::array_t<wp::float32> var_pair_adhesion,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_friction,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_pairid,
    wp::int32 var_worldid,
    wp::int32 & ret_0,
    wp::vec_t<5, wp::float32> & ret_1,
    wp::vec_t<2, wp::float32> & ret_2,
    wp::vec_t<2, wp::float32> & ret_3,
    wp::vec_t<5, wp::float32> & ret_4,
    wp::float32 & ret_5)
{
    //---------
    // primal vars
    const wp::int32 var_0 = -1;
    bool var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 0;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::int32 var_10;
    wp::vec_t<5, wp::float32>* var_11;
    wp::vec_t<5, wp::float32> var_12;
    const wp::int32 var_13 = 2;
    wp::vec_t<5, wp::float32> var_14;
    wp::shape_t* var_15;
    const wp::int32 var_16 = 0;
    wp::int32 var_17;
    wp::shape_t var_18;
    wp::int32 var_19;
    wp::vec_t<2, wp::float32>* var_20;
    wp::vec_t<2, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::vec_t<2, wp::float32> var_23;
    wp::shape_t* var_24;
    const wp::int32 var_25 = 0;
    wp::int32 var_26;
    wp::shape_t var_27;
    wp::int32 var_28;
    wp::vec_t<2, wp::float32>* var_29;
    wp::vec_t<2, wp::float32> var_30;
    const wp::int32 var_31 = 2;
    wp::vec_t<2, wp::float32> var_32;
    wp::shape_t* var_33;
    const wp::int32 var_34 = 0;
    wp::int32 var_35;
    wp::shape_t var_36;
    wp::int32 var_37;
    wp::vec_t<5, wp::float32>* var_38;
    wp::vec_t<5, wp::float32> var_39;
    const wp::int32 var_40 = 2;
    wp::vec_t<5, wp::float32> var_41;
    wp::shape_t* var_42;
    const wp::int32 var_43 = 0;
    wp::int32 var_44;
    wp::shape_t var_45;
    wp::int32 var_46;
    wp::float32* var_47;
    wp::float32 var_48;
    const wp::int32 var_49 = 2;
    wp::float32 var_50;
    const wp::int32 var_51 = 0;
    wp::int32 var_52;
    const wp::int32 var_53 = 1;
    wp::int32 var_54;
    wp::shape_t* var_55;
    const wp::int32 var_56 = 0;
    wp::int32 var_57;
    wp::shape_t var_58;
    wp::int32 var_59;
    wp::shape_t* var_60;
    const wp::int32 var_61 = 0;
    wp::int32 var_62;
    wp::shape_t var_63;
    wp::int32 var_64;
    wp::shape_t* var_65;
    const wp::int32 var_66 = 0;
    wp::int32 var_67;
    wp::shape_t var_68;
    wp::int32 var_69;
    wp::shape_t* var_70;
    const wp::int32 var_71 = 0;
    wp::int32 var_72;
    wp::shape_t var_73;
    wp::int32 var_74;
    wp::shape_t* var_75;
    const wp::int32 var_76 = 0;
    wp::int32 var_77;
    wp::shape_t var_78;
    wp::int32 var_79;
    wp::float32* var_80;
    wp::float32 var_81;
    const wp::int32 var_82 = 2;
    wp::float32 var_83;
    wp::float32* var_84;
    wp::float32 var_85;
    const wp::int32 var_86 = 2;
    wp::float32 var_87;
    wp::int32* var_88;
    wp::int32 var_89;
    const wp::int32 var_90 = 1;
    wp::int32 var_91;
    wp::int32* var_92;
    wp::int32 var_93;
    const wp::int32 var_94 = 1;
    wp::int32 var_95;
    wp::int32* var_96;
    wp::int32 var_97;
    const wp::int32 var_98 = 1;
    wp::int32 var_99;
    wp::int32* var_100;
    wp::int32 var_101;
    const wp::int32 var_102 = 1;
    wp::int32 var_103;
    wp::float32* var_104;
    wp::float32 var_105;
    const wp::int32 var_106 = 2;
    wp::float32 var_107;
    wp::float32* var_108;
    wp::float32 var_109;
    const wp::int32 var_110 = 2;
    wp::float32 var_111;
    bool var_112;
    const wp::float32 var_113 = 1.0;
    wp::int32 var_114;
    wp::vec_t<3, wp::float32>* var_115;
    wp::vec_t<3, wp::float32> var_116;
    const wp::int32 var_117 = 2;
    wp::vec_t<3, wp::float32> var_118;
    wp::float32 var_119;
    bool var_120;
    const wp::float32 var_121 = 0.0;
    wp::int32 var_122;
    wp::vec_t<3, wp::float32>* var_123;
    wp::vec_t<3, wp::float32> var_124;
    const wp::int32 var_125 = 2;
    wp::vec_t<3, wp::float32> var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    wp::float32 var_129;
    bool var_130;
    const wp::float32 var_131 = 1e-15;
    bool var_132;
    bool var_133;
    const wp::float32 var_134 = 0.5;
    wp::float32 var_135;
    bool var_136;
    bool var_137;
    bool var_138;
    const wp::float32 var_139 = 0.0;
    wp::float32 var_140;
    bool var_141;
    bool var_142;
    bool var_143;
    const wp::float32 var_144 = 1.0;
    wp::float32 var_145;
    wp::int32 var_146;
    wp::vec_t<3, wp::float32>* var_147;
    wp::vec_t<3, wp::float32>* var_148;
    wp::vec_t<3, wp::float32> var_149;
    const wp::int32 var_150 = 2;
    wp::vec_t<3, wp::float32> var_151;
    const wp::int32 var_152 = 2;
    wp::vec_t<3, wp::float32> var_153;
    wp::float32 var_154;
    wp::float32 var_155;
    wp::int32 var_156;
    wp::vec_t<3, wp::float32> var_157;
    wp::float32 var_158;
    wp::float32 var_159;
    wp::int32 var_160;
    wp::vec_t<3, wp::float32> var_161;
    wp::float32 var_162;
    const wp::int32 var_163 = 0;
    wp::float32 var_164;
    const wp::int32 var_165 = 0;
    wp::float32 var_166;
    const wp::int32 var_167 = 1;
    wp::float32 var_168;
    const wp::int32 var_169 = 2;
    wp::float32 var_170;
    const wp::int32 var_171 = 2;
    wp::float32 var_172;
    wp::vec_t<5, wp::float32> var_173;
    bool var_174;
    wp::vec_t<2, wp::float32>* var_175;
    const wp::int32 var_176 = 0;
    wp::float32 var_177;
    const wp::int32 var_178 = 2;
    wp::vec_t<2, wp::float32> var_179;
    const wp::float32 var_180 = 0.0;
    bool var_181;
    wp::vec_t<2, wp::float32>* var_182;
    const wp::int32 var_183 = 0;
    wp::float32 var_184;
    const wp::int32 var_185 = 2;
    wp::vec_t<2, wp::float32> var_186;
    const wp::float32 var_187 = 0.0;
    bool var_188;
    wp::vec_t<2, wp::float32>* var_189;
    wp::vec_t<2, wp::float32> var_190;
    const wp::int32 var_191 = 2;
    wp::vec_t<2, wp::float32> var_192;
    const wp::float32 var_193 = 1.0;
    wp::float32 var_194;
    wp::vec_t<2, wp::float32>* var_195;
    wp::vec_t<2, wp::float32> var_196;
    const wp::int32 var_197 = 2;
    wp::vec_t<2, wp::float32> var_198;
    wp::vec_t<2, wp::float32> var_199;
    wp::vec_t<2, wp::float32>* var_200;
    wp::vec_t<2, wp::float32>* var_201;
    wp::vec_t<2, wp::float32> var_202;
    const wp::int32 var_203 = 2;
    wp::vec_t<2, wp::float32> var_204;
    const wp::int32 var_205 = 2;
    wp::vec_t<2, wp::float32> var_206;
    wp::vec_t<2, wp::float32> var_207;
    const wp::float32 var_208 = 0.0;
    const wp::float32 var_209 = 0.0;
    wp::vec_t<2, wp::float32> var_210;
    wp::vec_t<5, wp::float32>* var_211;
    wp::vec_t<5, wp::float32> var_212;
    const wp::int32 var_213 = 2;
    wp::vec_t<5, wp::float32> var_214;
    const wp::float32 var_215 = 1.0;
    wp::float32 var_216;
    wp::vec_t<5, wp::float32>* var_217;
    wp::vec_t<5, wp::float32> var_218;
    const wp::int32 var_219 = 2;
    wp::vec_t<5, wp::float32> var_220;
    wp::vec_t<5, wp::float32> var_221;
    wp::int32 var_222;
    wp::vec_t<5, wp::float32> var_223;
    wp::vec_t<2, wp::float32> var_224;
    wp::vec_t<2, wp::float32> var_225;
    wp::vec_t<5, wp::float32> var_226;
    wp::float32 var_227;
    const wp::float32 var_228 = 1e-05;
    const wp::int32 var_229 = 0;
    wp::float32 var_230;
    wp::float32 var_231;
    const wp::int32 var_232 = 1;
    wp::float32 var_233;
    wp::float32 var_234;
    const wp::int32 var_235 = 2;
    wp::float32 var_236;
    wp::float32 var_237;
    const wp::int32 var_238 = 3;
    wp::float32 var_239;
    wp::float32 var_240;
    const wp::int32 var_241 = 4;
    wp::float32 var_242;
    wp::float32 var_243;
    wp::vec_t<5, wp::float32> var_244;
    //---------
    // forward
    // def contact_material_params(                                                           <L 321>
    // if pairid > -1:                                                                        <L 341>
    var_1 = (var_pairid > var_0);
    if (var_1) {
        // condim = pair_dim[pairid]                                                          <L 342>
        var_2 = wp::address(var_pair_dim, var_pairid);
        var_5 = wp::load(var_2, var_pair_dim, var_4);
        var_3 = wp::copy(var_5);
        // friction = pair_friction[worldid % pair_friction.shape[0], pairid]                 <L 343>
        var_6 = &(var_pair_friction.shape);
        var_9 = wp::load(var_6);
        var_8 = wp::extract(var_9, var_7);
        var_10 = wp::mod(var_worldid, var_8);
        var_11 = wp::address(var_pair_friction, var_10, var_pairid);
        var_14 = wp::load(var_11, var_pair_friction, var_13);
        var_12 = wp::copy(var_14);
        // solref = pair_solref[worldid % pair_solref.shape[0], pairid]                       <L 344>
        var_15 = &(var_pair_solref.shape);
        var_18 = wp::load(var_15);
        var_17 = wp::extract(var_18, var_16);
        var_19 = wp::mod(var_worldid, var_17);
        var_20 = wp::address(var_pair_solref, var_19, var_pairid);
        var_23 = wp::load(var_20, var_pair_solref, var_22);
        var_21 = wp::copy(var_23);
        // solreffriction = pair_solreffriction[worldid % pair_solreffriction.shape[0], pairid]       <L 345>
        var_24 = &(var_pair_solreffriction.shape);
        var_27 = wp::load(var_24);
        var_26 = wp::extract(var_27, var_25);
        var_28 = wp::mod(var_worldid, var_26);
        var_29 = wp::address(var_pair_solreffriction, var_28, var_pairid);
        var_32 = wp::load(var_29, var_pair_solreffriction, var_31);
        var_30 = wp::copy(var_32);
        // solimp = pair_solimp[worldid % pair_solimp.shape[0], pairid]                       <L 346>
        var_33 = &(var_pair_solimp.shape);
        var_36 = wp::load(var_33);
        var_35 = wp::extract(var_36, var_34);
        var_37 = wp::mod(var_worldid, var_35);
        var_38 = wp::address(var_pair_solimp, var_37, var_pairid);
        var_41 = wp::load(var_38, var_pair_solimp, var_40);
        var_39 = wp::copy(var_41);
        // adhesion = pair_adhesion[worldid % pair_adhesion.shape[0], pairid]                 <L 347>
        var_42 = &(var_pair_adhesion.shape);
        var_45 = wp::load(var_42);
        var_44 = wp::extract(var_45, var_43);
        var_46 = wp::mod(var_worldid, var_44);
        var_47 = wp::address(var_pair_adhesion, var_46, var_pairid);
        var_50 = wp::load(var_47, var_pair_adhesion, var_49);
        var_48 = wp::copy(var_50);
    }
    else {
        // g1 = geoms[0]                                                                      <L 349>
        var_52 = wp::extract(var_geoms, var_51);
        // g2 = geoms[1]                                                                      <L 350>
        var_54 = wp::extract(var_geoms, var_53);
        // solmix_id = worldid % geom_solmix.shape[0]                                         <L 351>
        var_55 = &(var_geom_solmix.shape);
        var_58 = wp::load(var_55);
        var_57 = wp::extract(var_58, var_56);
        var_59 = wp::mod(var_worldid, var_57);
        // friction_id = worldid % geom_friction.shape[0]                                     <L 352>
        var_60 = &(var_geom_friction.shape);
        var_63 = wp::load(var_60);
        var_62 = wp::extract(var_63, var_61);
        var_64 = wp::mod(var_worldid, var_62);
        // solref_id = worldid % geom_solref.shape[0]                                         <L 353>
        var_65 = &(var_geom_solref.shape);
        var_68 = wp::load(var_65);
        var_67 = wp::extract(var_68, var_66);
        var_69 = wp::mod(var_worldid, var_67);
        // solimp_id = worldid % geom_solimp.shape[0]                                         <L 354>
        var_70 = &(var_geom_solimp.shape);
        var_73 = wp::load(var_70);
        var_72 = wp::extract(var_73, var_71);
        var_74 = wp::mod(var_worldid, var_72);
        // adhesion_id = worldid % geom_adhesion.shape[0]                                     <L 355>
        var_75 = &(var_geom_adhesion.shape);
        var_78 = wp::load(var_75);
        var_77 = wp::extract(var_78, var_76);
        var_79 = wp::mod(var_worldid, var_77);
        // solmix1 = geom_solmix[solmix_id, g1]                                               <L 357>
        var_80 = wp::address(var_geom_solmix, var_59, var_52);
        var_83 = wp::load(var_80, var_geom_solmix, var_82);
        var_81 = wp::copy(var_83);
        // solmix2 = geom_solmix[solmix_id, g2]                                               <L 358>
        var_84 = wp::address(var_geom_solmix, var_59, var_54);
        var_87 = wp::load(var_84, var_geom_solmix, var_86);
        var_85 = wp::copy(var_87);
        // condim1 = geom_condim[g1]                                                          <L 360>
        var_88 = wp::address(var_geom_condim, var_52);
        var_91 = wp::load(var_88, var_geom_condim, var_90);
        var_89 = wp::copy(var_91);
        // condim2 = geom_condim[g2]                                                          <L 361>
        var_92 = wp::address(var_geom_condim, var_54);
        var_95 = wp::load(var_92, var_geom_condim, var_94);
        var_93 = wp::copy(var_95);
        // p1 = geom_priority[g1]                                                             <L 364>
        var_96 = wp::address(var_geom_priority, var_52);
        var_99 = wp::load(var_96, var_geom_priority, var_98);
        var_97 = wp::copy(var_99);
        // p2 = geom_priority[g2]                                                             <L 365>
        var_100 = wp::address(var_geom_priority, var_54);
        var_103 = wp::load(var_100, var_geom_priority, var_102);
        var_101 = wp::copy(var_103);
        // a1 = geom_adhesion[adhesion_id, g1]                                                <L 366>
        var_104 = wp::address(var_geom_adhesion, var_79, var_52);
        var_107 = wp::load(var_104, var_geom_adhesion, var_106);
        var_105 = wp::copy(var_107);
        // a2 = geom_adhesion[adhesion_id, g2]                                                <L 367>
        var_108 = wp::address(var_geom_adhesion, var_79, var_54);
        var_111 = wp::load(var_108, var_geom_adhesion, var_110);
        var_109 = wp::copy(var_111);
        // if p1 > p2:                                                                        <L 369>
        var_112 = (var_97 > var_101);
        if (var_112) {
            // mix = 1.0                                                                      <L 370>
            // condim = condim1                                                               <L 371>
            var_114 = wp::copy(var_89);
            // max_geom_friction = geom_friction[friction_id, g1]                             <L 372>
            var_115 = wp::address(var_geom_friction, var_64, var_52);
            var_118 = wp::load(var_115, var_geom_friction, var_117);
            var_116 = wp::copy(var_118);
            // adhesion = a1                                                                  <L 373>
            var_119 = wp::copy(var_105);
        }
        else {
            // elif p2 > p1:                                                                  <L 374>
            var_120 = (var_101 > var_97);
            if (var_120) {
                // mix = 0.0                                                                  <L 375>
                // condim = condim2                                                           <L 376>
                var_122 = wp::copy(var_93);
                // max_geom_friction = geom_friction[friction_id, g2]                         <L 377>
                var_123 = wp::address(var_geom_friction, var_64, var_54);
                var_126 = wp::load(var_123, var_geom_friction, var_125);
                var_124 = wp::copy(var_126);
                // adhesion = a2                                                              <L 378>
                var_127 = wp::copy(var_109);
            }
            else {
                // mix = safe_div(solmix1, solmix1 + solmix2)                                 <L 380>
                var_128 = wp::add(var_81, var_85);
                var_129 = safe_div_0(var_81, var_128);
                // mix = wp.where((solmix1 < MJ_MINVAL) and (solmix2 < MJ_MINVAL), 0.5, mix)       <L 381>
                var_132 = (var_81 < var_131);
                var_130 = var_132;
                if (var_130) {
                    var_133 = (var_85 < var_131);
                    var_130 = var_130 && var_133;
                }
                var_135 = wp::where(var_130, var_134, var_129);
                // mix = wp.where((solmix1 < MJ_MINVAL) and (solmix2 >= MJ_MINVAL), 0.0, mix)       <L 382>
                var_137 = (var_81 < var_131);
                var_136 = var_137;
                if (var_136) {
                    var_138 = (var_85 >= var_131);
                    var_136 = var_136 && var_138;
                }
                var_140 = wp::where(var_136, var_139, var_135);
                // mix = wp.where((solmix1 >= MJ_MINVAL) and (solmix2 < MJ_MINVAL), 1.0, mix)       <L 383>
                var_142 = (var_81 >= var_131);
                var_141 = var_142;
                if (var_141) {
                    var_143 = (var_85 < var_131);
                    var_141 = var_141 && var_143;
                }
                var_145 = wp::where(var_141, var_144, var_140);
                // condim = wp.max(condim1, condim2)                                          <L 384>
                var_146 = wp::max(var_89, var_93);
                // max_geom_friction = wp.max(geom_friction[friction_id, g1], geom_friction[friction_id, g2])       <L 385>
                var_147 = wp::address(var_geom_friction, var_64, var_52);
                var_148 = wp::address(var_geom_friction, var_64, var_54);
                var_151 = wp::load(var_147, var_geom_friction, var_150);
                var_153 = wp::load(var_148, var_geom_friction, var_152);
                var_149 = wp::max(var_151, var_153);
                // adhesion = a1 + a2                                                         <L 386>
                var_154 = wp::add(var_105, var_109);
            }
            var_155 = wp::where(var_120, var_121, var_145);
            var_156 = wp::where(var_120, var_122, var_146);
            var_157 = wp::where(var_120, var_124, var_149);
            var_158 = wp::where(var_120, var_127, var_154);
        }
        var_159 = wp::where(var_112, var_113, var_155);
        var_160 = wp::where(var_112, var_114, var_156);
        var_161 = wp::where(var_112, var_116, var_157);
        var_162 = wp::where(var_112, var_119, var_158);
        // friction = vec5(                                                                   <L 388>
        // max_geom_friction[0],                                                              <L 389>
        var_164 = wp::extract(var_161, var_163);
        // max_geom_friction[0],                                                              <L 390>
        var_166 = wp::extract(var_161, var_165);
        // max_geom_friction[1],                                                              <L 391>
        var_168 = wp::extract(var_161, var_167);
        // max_geom_friction[2],                                                              <L 392>
        var_170 = wp::extract(var_161, var_169);
        // max_geom_friction[2],                                                              <L 393>
        var_172 = wp::extract(var_161, var_171);
        var_173 = wp::vec_t<5, wp::float32>({var_164, var_166, var_168, var_170, var_172});
        // if geom_solref[solref_id, g1][0] > 0.0 and geom_solref[solref_id, g2][0] > 0.0:       <L 396>
        var_175 = wp::address(var_geom_solref, var_69, var_52);
        var_179 = wp::load(var_175, var_geom_solref, var_178);
        var_177 = wp::extract(var_179, var_176);
        var_181 = (var_177 > var_180);
        var_174 = var_181;
        if (var_174) {
            var_182 = wp::address(var_geom_solref, var_69, var_54);
            var_186 = wp::load(var_182, var_geom_solref, var_185);
            var_184 = wp::extract(var_186, var_183);
            var_188 = (var_184 > var_187);
            var_174 = var_174 && var_188;
        }
        if (var_174) {
            // solref = mix * geom_solref[solref_id, g1] + (1.0 - mix) * geom_solref[solref_id, g2]       <L 397>
            var_189 = wp::address(var_geom_solref, var_69, var_52);
            var_192 = wp::load(var_189, var_geom_solref, var_191);
            var_190 = wp::mul(var_159, var_192);
            var_194 = wp::sub(var_193, var_159);
            var_195 = wp::address(var_geom_solref, var_69, var_54);
            var_198 = wp::load(var_195, var_geom_solref, var_197);
            var_196 = wp::mul(var_194, var_198);
            var_199 = wp::add(var_190, var_196);
        }
        else {
            // solref = wp.min(geom_solref[solref_id, g1], geom_solref[solref_id, g2])        <L 399>
            var_200 = wp::address(var_geom_solref, var_69, var_52);
            var_201 = wp::address(var_geom_solref, var_69, var_54);
            var_204 = wp::load(var_200, var_geom_solref, var_203);
            var_206 = wp::load(var_201, var_geom_solref, var_205);
            var_202 = wp::min(var_204, var_206);
        }
        var_207 = wp::where(var_174, var_199, var_202);
        // solreffriction = wp.vec2(0.0, 0.0)                                                 <L 401>
        var_210 = wp::vec_t<2, wp::float32>(var_208, var_209);
        // solimp = mix * geom_solimp[solimp_id, g1] + (1.0 - mix) * geom_solimp[solimp_id, g2]       <L 402>
        var_211 = wp::address(var_geom_solimp, var_74, var_52);
        var_214 = wp::load(var_211, var_geom_solimp, var_213);
        var_212 = wp::mul(var_159, var_214);
        var_216 = wp::sub(var_215, var_159);
        var_217 = wp::address(var_geom_solimp, var_74, var_54);
        var_220 = wp::load(var_217, var_geom_solimp, var_219);
        var_218 = wp::mul(var_216, var_220);
        var_221 = wp::add(var_212, var_218);
    }
    var_222 = wp::where(var_1, var_3, var_160);
    var_223 = wp::where(var_1, var_12, var_173);
    var_224 = wp::where(var_1, var_21, var_207);
    var_225 = wp::where(var_1, var_30, var_210);
    var_226 = wp::where(var_1, var_39, var_221);
    var_227 = wp::where(var_1, var_48, var_162);
    // friction = vec5(                                                                       <L 404>
    // wp.max(MJ_MINMU, friction[0]),                                                         <L 405>
    var_230 = wp::extract(var_223, var_229);
    var_231 = wp::max(var_228, var_230);
    // wp.max(MJ_MINMU, friction[1]),                                                         <L 406>
    var_233 = wp::extract(var_223, var_232);
    var_234 = wp::max(var_228, var_233);
    // wp.max(MJ_MINMU, friction[2]),                                                         <L 407>
    var_236 = wp::extract(var_223, var_235);
    var_237 = wp::max(var_228, var_236);
    // wp.max(MJ_MINMU, friction[3]),                                                         <L 408>
    var_239 = wp::extract(var_223, var_238);
    var_240 = wp::max(var_228, var_239);
    // wp.max(MJ_MINMU, friction[4]),                                                         <L 409>
    var_242 = wp::extract(var_223, var_241);
    var_243 = wp::max(var_228, var_242);
    var_244 = wp::vec_t<5, wp::float32>({var_231, var_234, var_237, var_240, var_243});
    // return condim, friction, solref, solreffriction, solimp, adhesion                      <L 412>
    ret_0 = var_222;
    ret_1 = var_244;
    ret_2 = var_224;
    ret_3 = var_225;
    ret_4 = var_226;
    ret_5 = var_227;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:416
static void contact_params_0(
    wp::array_t<wp::int32> var_geom_condim,
    wp::array_t<wp::int32> var_geom_priority,
    wp::array_t<wp::float32> var_geom_solmix,
    wp::array_t<wp::vec_t<2, wp::float32>> var_geom_solref,
    wp::array_t<wp::vec_t<5, wp::float32>> var_geom_solimp,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_friction,
    wp::array_t<wp::float32> var_geom_margin,
    wp::array_t<wp::float32> var_geom_gap,
    wp::array_t<wp::float32> var_geom_adhesion,
    wp::array_t<wp::int32> var_pair_dim,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solref,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solreffriction,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_solimp,
    wp::array_t<wp::float32> var_pair_margin,
    wp::array_t<wp::float32> var_pair_gap,
    wp::array_t<wp::float32> var_pair_adhesion,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_friction,
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pair_in,
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pairid_in,
    wp::int32 var_cid,
    wp::int32 var_worldid,
    wp::vec_t<2, wp::int32> & ret_0,
    wp::float32 & ret_1,
    wp::float32 & ret_2,
    wp::int32 & ret_3,
    wp::vec_t<5, wp::float32> & ret_4,
    wp::vec_t<2, wp::float32> & ret_5,
    wp::vec_t<2, wp::float32> & ret_6,
    wp::vec_t<5, wp::float32> & ret_7,
    wp::float32 & ret_8)
{
    //---------
    // primal vars
    wp::vec_t<2, wp::int32>* var_0;
    wp::vec_t<2, wp::int32> var_1;
    const wp::int32 var_2 = 1;
    wp::vec_t<2, wp::int32> var_3;
    wp::vec_t<2, wp::int32>* var_4;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    const wp::int32 var_7 = 1;
    wp::vec_t<2, wp::int32> var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::int32 var_11;
    wp::vec_t<5, wp::float32> var_12;
    wp::vec_t<2, wp::float32> var_13;
    wp::vec_t<2, wp::float32> var_14;
    wp::vec_t<5, wp::float32> var_15;
    wp::float32 var_16;
    //---------
    // forward
    // def contact_params(                                                                    <L 417>
    // geoms = collision_pair_in[cid]                                                         <L 447>
    var_0 = wp::address(var_collision_pair_in, var_cid);
    var_3 = wp::load(var_0, var_collision_pair_in, var_2);
    var_1 = wp::copy(var_3);
    // pairid = collision_pairid_in[cid][0]                                                   <L 448>
    var_4 = wp::address(var_collision_pairid_in, var_cid);
    var_8 = wp::load(var_4, var_collision_pairid_in, var_7);
    var_6 = wp::extract(var_8, var_5);
    // margin, gap = contact_margin_gap(geom_margin, geom_gap, pair_margin, pair_gap, geoms, pairid, worldid)       <L 450>
    contact_margin_gap_0(var_geom_margin, var_geom_gap, var_pair_margin, var_pair_gap, var_1, var_6, var_worldid, var_9, var_10);
    // condim, friction, solref, solreffriction, solimp, adhesion = contact_material_params(       <L 451>
    // geom_condim,                                                                           <L 452>
    // geom_priority,                                                                         <L 453>
    // geom_solmix,                                                                           <L 454>
    // geom_solref,                                                                           <L 455>
    // geom_solimp,                                                                           <L 456>
    // geom_friction,                                                                         <L 457>
    // geom_adhesion,                                                                         <L 458>
    // pair_dim,                                                                              <L 459>
    // pair_solref,                                                                           <L 460>
    // pair_solreffriction,                                                                   <L 461>
    // pair_solimp,                                                                           <L 462>
    // pair_adhesion,                                                                         <L 463>
    // pair_friction,                                                                         <L 464>
    // geoms,                                                                                 <L 465>
    // pairid,                                                                                <L 466>
    // worldid,                                                                               <L 467>
    contact_material_params_0(var_geom_condim, var_geom_priority, var_geom_solmix, var_geom_solref, var_geom_solimp, var_geom_friction, var_geom_adhesion, var_pair_dim, var_pair_solref, var_pair_solreffriction, var_pair_solimp, var_pair_adhesion, var_pair_friction, var_1, var_6, var_worldid, var_11, var_12, var_13, var_14, var_15, var_16);
    // return geoms, margin, gap, condim, friction, solref, solreffriction, solimp, adhesion       <L 470>
    ret_0 = var_1;
    ret_1 = var_9;
    ret_2 = var_10;
    ret_3 = var_11;
    ret_4 = var_12;
    ret_5 = var_13;
    ret_6 = var_14;
    ret_7 = var_15;
    ret_8 = var_16;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:65
static void geom_collision_pair_from_types_0(
    wp::array_t<wp::int32> var_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size,
    wp::array_t<wp::int32> var_mesh_vertadr,
    wp::array_t<wp::int32> var_mesh_vertnum,
    wp::array_t<wp::int32> var_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert,
    wp::array_t<wp::int32> var_mesh_graph,
    wp::array_t<wp::int32> var_mesh_polynum,
    wp::array_t<wp::int32> var_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_polynormal,
    wp::array_t<wp::int32> var_mesh_polyvertadr,
    wp::array_t<wp::int32> var_mesh_polyvertnum,
    wp::array_t<wp::int32> var_mesh_polyvert,
    wp::array_t<wp::int32> var_mesh_polymapadr,
    wp::array_t<wp::int32> var_mesh_polymapnum,
    wp::array_t<wp::int32> var_mesh_polymap,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in,
    wp::int32 var_geom_type1,
    wp::int32 var_geom_type2,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_worldid,
    Geom_4022bfa7 & ret_0,
    Geom_4022bfa7 & ret_1)
{
    //---------
    // primal vars
    Geom_4022bfa7 var_0;
    Geom_4022bfa7 var_1;
    const wp::int32 var_2 = 0;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::vec_t<3, wp::float32>* var_6;
    wp::vec_t<3, wp::float32> var_7;
    const wp::int32 var_8 = 2;
    wp::vec_t<3, wp::float32> var_9;
    wp::mat_t<3, 3, wp::float32>* var_10;
    wp::mat_t<3, 3, wp::float32> var_11;
    const wp::int32 var_12 = 2;
    wp::mat_t<3, 3, wp::float32> var_13;
    wp::shape_t* var_14;
    const wp::int32 var_15 = 0;
    wp::int32 var_16;
    wp::shape_t var_17;
    wp::int32 var_18;
    wp::vec_t<3, wp::float32>* var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    wp::mat_t<3, 3, wp::float32>* var_23;
    const wp::int32 var_24 = 0;
    const wp::int32 var_25 = 2;
    wp::float32 var_26;
    wp::mat_t<3, 3, wp::float32> var_27;
    wp::mat_t<3, 3, wp::float32>* var_28;
    const wp::int32 var_29 = 1;
    const wp::int32 var_30 = 2;
    wp::float32 var_31;
    wp::mat_t<3, 3, wp::float32> var_32;
    wp::mat_t<3, 3, wp::float32>* var_33;
    const wp::int32 var_34 = 2;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    wp::mat_t<3, 3, wp::float32> var_37;
    wp::vec_t<3, wp::float32> var_38;
    wp::vec_t<3, wp::float32>* var_39;
    wp::vec_t<3, wp::float32> var_40;
    const wp::int32 var_41 = 2;
    wp::vec_t<3, wp::float32> var_42;
    wp::mat_t<3, 3, wp::float32>* var_43;
    wp::mat_t<3, 3, wp::float32> var_44;
    const wp::int32 var_45 = 2;
    wp::mat_t<3, 3, wp::float32> var_46;
    wp::shape_t* var_47;
    const wp::int32 var_48 = 0;
    wp::int32 var_49;
    wp::shape_t var_50;
    wp::int32 var_51;
    wp::vec_t<3, wp::float32>* var_52;
    wp::vec_t<3, wp::float32> var_53;
    const wp::int32 var_54 = 2;
    wp::vec_t<3, wp::float32> var_55;
    wp::mat_t<3, 3, wp::float32>* var_56;
    const wp::int32 var_57 = 0;
    const wp::int32 var_58 = 2;
    wp::float32 var_59;
    wp::mat_t<3, 3, wp::float32> var_60;
    wp::mat_t<3, 3, wp::float32>* var_61;
    const wp::int32 var_62 = 1;
    const wp::int32 var_63 = 2;
    wp::float32 var_64;
    wp::mat_t<3, 3, wp::float32> var_65;
    wp::mat_t<3, 3, wp::float32>* var_66;
    const wp::int32 var_67 = 2;
    const wp::int32 var_68 = 2;
    wp::float32 var_69;
    wp::mat_t<3, 3, wp::float32> var_70;
    wp::vec_t<3, wp::float32> var_71;
    wp::shape_t* var_72;
    const wp::int32 var_73 = 0;
    wp::int32 var_74;
    wp::shape_t var_75;
    wp::int32 var_76;
    const wp::int32 var_77 = 7;
    bool var_78;
    wp::int32* var_79;
    wp::int32 var_80;
    const wp::int32 var_81 = 2;
    wp::int32 var_82;
    const wp::int32 var_83 = 0;
    bool var_84;
    wp::int32* var_85;
    const wp::int32 var_86 = -1;
    wp::int32 var_87;
    const wp::int32 var_88 = 1;
    wp::int32 var_89;
    const wp::int32 var_90 = 0;
    bool var_91;
    wp::int32* var_92;
    const wp::int32 var_93 = -1;
    wp::int32 var_94;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    const wp::int32 var_97 = 0;
    bool var_98;
    wp::int32* var_99;
    const wp::int32 var_100 = -1;
    wp::int32 var_101;
    const wp::int32 var_102 = 1;
    wp::int32 var_103;
    const wp::int32 var_104 = 0;
    bool var_105;
    wp::int32* var_106;
    const wp::int32 var_107 = -1;
    wp::int32 var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    const wp::int32 var_111 = 0;
    bool var_112;
    wp::int32* var_113;
    const wp::int32 var_114 = -1;
    wp::int32 var_115;
    const wp::int32 var_116 = 1;
    wp::int32 var_117;
    const wp::int32 var_118 = 7;
    bool var_119;
    wp::int32* var_120;
    wp::int32 var_121;
    const wp::int32 var_122 = 2;
    wp::int32 var_123;
    const wp::int32 var_124 = 0;
    bool var_125;
    wp::int32* var_126;
    const wp::int32 var_127 = -1;
    wp::int32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    const wp::int32 var_131 = 0;
    bool var_132;
    wp::int32* var_133;
    const wp::int32 var_134 = -1;
    wp::int32 var_135;
    const wp::int32 var_136 = 1;
    wp::int32 var_137;
    const wp::int32 var_138 = 0;
    bool var_139;
    wp::int32* var_140;
    const wp::int32 var_141 = -1;
    wp::int32 var_142;
    const wp::int32 var_143 = 1;
    wp::int32 var_144;
    const wp::int32 var_145 = 0;
    bool var_146;
    wp::int32* var_147;
    const wp::int32 var_148 = -1;
    wp::int32 var_149;
    const wp::int32 var_150 = 1;
    wp::int32 var_151;
    const wp::int32 var_152 = 0;
    bool var_153;
    wp::int32* var_154;
    const wp::int32 var_155 = -1;
    wp::int32 var_156;
    const wp::int32 var_157 = 1;
    wp::int32 var_158;
    wp::int32 var_159;
    const wp::int32 var_160 = -1;
    const wp::float32 var_161 = 0.0;
    const wp::int32 var_162 = -1;
    const wp::float32 var_163 = 0.0;
    //---------
    // forward
    // def geom_collision_pair_from_types(                                                    <L 66>
    // geom1 = Geom()                                                                         <L 93>
    var_0 = Geom_4022bfa7();
    // geom2 = Geom()                                                                         <L 94>
    var_1 = Geom_4022bfa7();
    // g1 = geoms[0]                                                                          <L 96>
    var_3 = wp::extract(var_geoms, var_2);
    // g2 = geoms[1]                                                                          <L 97>
    var_5 = wp::extract(var_geoms, var_4);
    // geom1.pos = geom_xpos_in[worldid, g1]                                                  <L 99>
    var_6 = wp::address(var_geom_xpos_in, var_worldid, var_3);
    var_9 = wp::load(var_6, var_geom_xpos_in, var_8);
    var_7 = wp::copy(var_9);
    var_0.pos = var_7;
    // geom1.rot = geom_xmat_in[worldid, g1]                                                  <L 100>
    var_10 = wp::address(var_geom_xmat_in, var_worldid, var_3);
    var_13 = wp::load(var_10, var_geom_xmat_in, var_12);
    var_11 = wp::copy(var_13);
    var_0.rot = var_11;
    // geom1.size = geom_size[worldid % geom_size.shape[0], g1]                               <L 101>
    var_14 = &(var_geom_size.shape);
    var_17 = wp::load(var_14);
    var_16 = wp::extract(var_17, var_15);
    var_18 = wp::mod(var_worldid, var_16);
    var_19 = wp::address(var_geom_size, var_18, var_3);
    var_22 = wp::load(var_19, var_geom_size, var_21);
    var_20 = wp::copy(var_22);
    var_0.size = var_20;
    // geom1.normal = wp.vec3(geom1.rot[0, 2], geom1.rot[1, 2], geom1.rot[2, 2])              <L 103>
    var_23 = &((var_0).rot);
    var_27 = wp::load(var_23);
    var_26 = wp::extract(var_27, var_24, var_25);
    var_28 = &((var_0).rot);
    var_32 = wp::load(var_28);
    var_31 = wp::extract(var_32, var_29, var_30);
    var_33 = &((var_0).rot);
    var_37 = wp::load(var_33);
    var_36 = wp::extract(var_37, var_34, var_35);
    var_38 = wp::vec_t<3, wp::float32>(var_26, var_31, var_36);
    var_0.normal = var_38;
    // geom2.pos = geom_xpos_in[worldid, g2]                                                  <L 105>
    var_39 = wp::address(var_geom_xpos_in, var_worldid, var_5);
    var_42 = wp::load(var_39, var_geom_xpos_in, var_41);
    var_40 = wp::copy(var_42);
    var_1.pos = var_40;
    // geom2.rot = geom_xmat_in[worldid, g2]                                                  <L 106>
    var_43 = wp::address(var_geom_xmat_in, var_worldid, var_5);
    var_46 = wp::load(var_43, var_geom_xmat_in, var_45);
    var_44 = wp::copy(var_46);
    var_1.rot = var_44;
    // geom2.size = geom_size[worldid % geom_size.shape[0], g2]                               <L 107>
    var_47 = &(var_geom_size.shape);
    var_50 = wp::load(var_47);
    var_49 = wp::extract(var_50, var_48);
    var_51 = wp::mod(var_worldid, var_49);
    var_52 = wp::address(var_geom_size, var_51, var_5);
    var_55 = wp::load(var_52, var_geom_size, var_54);
    var_53 = wp::copy(var_55);
    var_1.size = var_53;
    // geom2.normal = wp.vec3(geom2.rot[0, 2], geom2.rot[1, 2], geom2.rot[2, 2])              <L 109>
    var_56 = &((var_1).rot);
    var_60 = wp::load(var_56);
    var_59 = wp::extract(var_60, var_57, var_58);
    var_61 = &((var_1).rot);
    var_65 = wp::load(var_61);
    var_64 = wp::extract(var_65, var_62, var_63);
    var_66 = &((var_1).rot);
    var_70 = wp::load(var_66);
    var_69 = wp::extract(var_70, var_67, var_68);
    var_71 = wp::vec_t<3, wp::float32>(var_59, var_64, var_69);
    var_1.normal = var_71;
    // dataid_setid = worldid % geom_dataid.shape[0]                                          <L 111>
    var_72 = &(var_geom_dataid.shape);
    var_75 = wp::load(var_72);
    var_74 = wp::extract(var_75, var_73);
    var_76 = wp::mod(var_worldid, var_74);
    // if geom_type1 == GeomType.MESH:                                                        <L 113>
    var_78 = (var_geom_type1 == var_77);
    if (var_78) {
        // dataid = geom_dataid[dataid_setid, g1]                                             <L 114>
        var_79 = wp::address(var_geom_dataid, var_76, var_3);
        var_82 = wp::load(var_79, var_geom_dataid, var_81);
        var_80 = wp::copy(var_82);
        // geom1.vertadr = wp.where(dataid >= 0, mesh_vertadr[dataid], -1)                    <L 115>
        var_84 = (var_80 >= var_83);
        var_85 = wp::address(var_mesh_vertadr, var_80);
        var_89 = wp::load(var_85, var_mesh_vertadr, var_88);
        var_87 = wp::where(var_84, var_89, var_86);
        var_0.vertadr = var_87;
        // geom1.vertnum = wp.where(dataid >= 0, mesh_vertnum[dataid], -1)                    <L 116>
        var_91 = (var_80 >= var_90);
        var_92 = wp::address(var_mesh_vertnum, var_80);
        var_96 = wp::load(var_92, var_mesh_vertnum, var_95);
        var_94 = wp::where(var_91, var_96, var_93);
        var_0.vertnum = var_94;
        // geom1.graphadr = wp.where(dataid >= 0, mesh_graphadr[dataid], -1)                  <L 117>
        var_98 = (var_80 >= var_97);
        var_99 = wp::address(var_mesh_graphadr, var_80);
        var_103 = wp::load(var_99, var_mesh_graphadr, var_102);
        var_101 = wp::where(var_98, var_103, var_100);
        var_0.graphadr = var_101;
        // geom1.mesh_polynum = wp.where(dataid >= 0, mesh_polynum[dataid], -1)               <L 118>
        var_105 = (var_80 >= var_104);
        var_106 = wp::address(var_mesh_polynum, var_80);
        var_110 = wp::load(var_106, var_mesh_polynum, var_109);
        var_108 = wp::where(var_105, var_110, var_107);
        var_0.mesh_polynum = var_108;
        // geom1.mesh_polyadr = wp.where(dataid >= 0, mesh_polyadr[dataid], -1)               <L 119>
        var_112 = (var_80 >= var_111);
        var_113 = wp::address(var_mesh_polyadr, var_80);
        var_117 = wp::load(var_113, var_mesh_polyadr, var_116);
        var_115 = wp::where(var_112, var_117, var_114);
        var_0.mesh_polyadr = var_115;
        // geom1.vert = mesh_vert                                                             <L 121>
        var_0.vert = var_mesh_vert;
        // geom1.graph = mesh_graph                                                           <L 122>
        var_0.graph = var_mesh_graph;
        // geom1.mesh_polynormal = mesh_polynormal                                            <L 123>
        var_0.mesh_polynormal = var_mesh_polynormal;
        // geom1.mesh_polyvertadr = mesh_polyvertadr                                          <L 124>
        var_0.mesh_polyvertadr = var_mesh_polyvertadr;
        // geom1.mesh_polyvertnum = mesh_polyvertnum                                          <L 125>
        var_0.mesh_polyvertnum = var_mesh_polyvertnum;
        // geom1.mesh_polyvert = mesh_polyvert                                                <L 126>
        var_0.mesh_polyvert = var_mesh_polyvert;
        // geom1.mesh_polymapadr = mesh_polymapadr                                            <L 127>
        var_0.mesh_polymapadr = var_mesh_polymapadr;
        // geom1.mesh_polymapnum = mesh_polymapnum                                            <L 128>
        var_0.mesh_polymapnum = var_mesh_polymapnum;
        // geom1.mesh_polymap = mesh_polymap                                                  <L 129>
        var_0.mesh_polymap = var_mesh_polymap;
    }
    // if geom_type2 == GeomType.MESH:                                                        <L 131>
    var_119 = (var_geom_type2 == var_118);
    if (var_119) {
        // dataid = geom_dataid[dataid_setid, g2]                                             <L 132>
        var_120 = wp::address(var_geom_dataid, var_76, var_5);
        var_123 = wp::load(var_120, var_geom_dataid, var_122);
        var_121 = wp::copy(var_123);
        // geom2.vertadr = wp.where(dataid >= 0, mesh_vertadr[dataid], -1)                    <L 133>
        var_125 = (var_121 >= var_124);
        var_126 = wp::address(var_mesh_vertadr, var_121);
        var_130 = wp::load(var_126, var_mesh_vertadr, var_129);
        var_128 = wp::where(var_125, var_130, var_127);
        var_1.vertadr = var_128;
        // geom2.vertnum = wp.where(dataid >= 0, mesh_vertnum[dataid], -1)                    <L 134>
        var_132 = (var_121 >= var_131);
        var_133 = wp::address(var_mesh_vertnum, var_121);
        var_137 = wp::load(var_133, var_mesh_vertnum, var_136);
        var_135 = wp::where(var_132, var_137, var_134);
        var_1.vertnum = var_135;
        // geom2.graphadr = wp.where(dataid >= 0, mesh_graphadr[dataid], -1)                  <L 135>
        var_139 = (var_121 >= var_138);
        var_140 = wp::address(var_mesh_graphadr, var_121);
        var_144 = wp::load(var_140, var_mesh_graphadr, var_143);
        var_142 = wp::where(var_139, var_144, var_141);
        var_1.graphadr = var_142;
        // geom2.mesh_polynum = wp.where(dataid >= 0, mesh_polynum[dataid], -1)               <L 136>
        var_146 = (var_121 >= var_145);
        var_147 = wp::address(var_mesh_polynum, var_121);
        var_151 = wp::load(var_147, var_mesh_polynum, var_150);
        var_149 = wp::where(var_146, var_151, var_148);
        var_1.mesh_polynum = var_149;
        // geom2.mesh_polyadr = wp.where(dataid >= 0, mesh_polyadr[dataid], -1)               <L 137>
        var_153 = (var_121 >= var_152);
        var_154 = wp::address(var_mesh_polyadr, var_121);
        var_158 = wp::load(var_154, var_mesh_polyadr, var_157);
        var_156 = wp::where(var_153, var_158, var_155);
        var_1.mesh_polyadr = var_156;
        // geom2.vert = mesh_vert                                                             <L 139>
        var_1.vert = var_mesh_vert;
        // geom2.graph = mesh_graph                                                           <L 140>
        var_1.graph = var_mesh_graph;
        // geom2.mesh_polynormal = mesh_polynormal                                            <L 141>
        var_1.mesh_polynormal = var_mesh_polynormal;
        // geom2.mesh_polyvertadr = mesh_polyvertadr                                          <L 142>
        var_1.mesh_polyvertadr = var_mesh_polyvertadr;
        // geom2.mesh_polyvertnum = mesh_polyvertnum                                          <L 143>
        var_1.mesh_polyvertnum = var_mesh_polyvertnum;
        // geom2.mesh_polyvert = mesh_polyvert                                                <L 144>
        var_1.mesh_polyvert = var_mesh_polyvert;
        // geom2.mesh_polymapadr = mesh_polymapadr                                            <L 145>
        var_1.mesh_polymapadr = var_mesh_polymapadr;
        // geom2.mesh_polymapnum = mesh_polymapnum                                            <L 146>
        var_1.mesh_polymapnum = var_mesh_polymapnum;
        // geom2.mesh_polymap = mesh_polymap                                                  <L 147>
        var_1.mesh_polymap = var_mesh_polymap;
    }
    var_159 = wp::where(var_119, var_121, var_80);
    // geom1.index = -1                                                                       <L 149>
    var_0.index = var_160;
    // geom1.margin = 0.0                                                                     <L 150>
    var_0.margin = var_161;
    // geom2.index = -1                                                                       <L 152>
    var_1.index = var_162;
    // geom2.margin = 0.0                                                                     <L 153>
    var_1.margin = var_163;
    // return geom1, geom2                                                                    <L 155>
    ret_0 = var_0;
    ret_1 = var_1;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:158
static void geom_collision_pair_0(
    wp::array_t<wp::int32> var_geom_type,
    wp::array_t<wp::int32> var_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size,
    wp::array_t<wp::int32> var_mesh_vertadr,
    wp::array_t<wp::int32> var_mesh_vertnum,
    wp::array_t<wp::int32> var_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert,
    wp::array_t<wp::int32> var_mesh_graph,
    wp::array_t<wp::int32> var_mesh_polynum,
    wp::array_t<wp::int32> var_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_polynormal,
    wp::array_t<wp::int32> var_mesh_polyvertadr,
    wp::array_t<wp::int32> var_mesh_polyvertnum,
    wp::array_t<wp::int32> var_mesh_polyvert,
    wp::array_t<wp::int32> var_mesh_polymapadr,
    wp::array_t<wp::int32> var_mesh_polymapnum,
    wp::array_t<wp::int32> var_mesh_polymap,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_worldid,
    Geom_4022bfa7 & ret_0,
    Geom_4022bfa7 & ret_1)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::int32* var_8;
    wp::int32 var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    Geom_4022bfa7 var_12;
    Geom_4022bfa7 var_13;
    //---------
    // forward
    // def geom_collision_pair(                                                               <L 159>
    // geom_type1 = geom_type[geoms[0]]                                                       <L 185>
    var_1 = wp::extract(var_geoms, var_0);
    var_2 = wp::address(var_geom_type, var_1);
    var_5 = wp::load(var_2, var_geom_type, var_4);
    var_3 = wp::copy(var_5);
    // geom_type2 = geom_type[geoms[1]]                                                       <L 186>
    var_7 = wp::extract(var_geoms, var_6);
    var_8 = wp::address(var_geom_type, var_7);
    var_11 = wp::load(var_8, var_geom_type, var_10);
    var_9 = wp::copy(var_11);
    // return geom_collision_pair_from_types(                                                 <L 187>
    // geom_dataid,                                                                           <L 188>
    // geom_size,                                                                             <L 189>
    // mesh_vertadr,                                                                          <L 190>
    // mesh_vertnum,                                                                          <L 191>
    // mesh_graphadr,                                                                         <L 192>
    // mesh_vert,                                                                             <L 193>
    // mesh_graph,                                                                            <L 194>
    // mesh_polynum,                                                                          <L 195>
    // mesh_polyadr,                                                                          <L 196>
    // mesh_polynormal,                                                                       <L 197>
    // mesh_polyvertadr,                                                                      <L 198>
    // mesh_polyvertnum,                                                                      <L 199>
    // mesh_polyvert,                                                                         <L 200>
    // mesh_polymapadr,                                                                       <L 201>
    // mesh_polymapnum,                                                                       <L 202>
    // mesh_polymap,                                                                          <L 203>
    // geom_xpos_in,                                                                          <L 204>
    // geom_xmat_in,                                                                          <L 205>
    // geom_type1,                                                                            <L 206>
    // geom_type2,                                                                            <L 207>
    // geoms,                                                                                 <L 208>
    // worldid,                                                                               <L 209>
    geom_collision_pair_from_types_0(var_geom_dataid, var_geom_size, var_mesh_vertadr, var_mesh_vertnum, var_mesh_graphadr, var_mesh_vert, var_mesh_graph, var_mesh_polynum, var_mesh_polyadr, var_mesh_polynormal, var_mesh_polyvertadr, var_mesh_polyvertnum, var_mesh_polyvert, var_mesh_polymapadr, var_mesh_polymapnum, var_mesh_polymap, var_geom_xpos_in, var_geom_xmat_in, var_3, var_9, var_geoms, var_worldid, var_12, var_13);
    ret_0 = var_12;
    ret_1 = var_13;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2596
static bool _supports_multiccd_0(
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2)
{
    //---------
    // primal vars
    bool var_0;
    const wp::int32 var_1 = 6;
    bool var_2;
    const wp::int32 var_3 = 7;
    bool var_4;
    const wp::int32 var_5 = 5;
    bool var_6;
    bool var_7;
    const wp::int32 var_8 = 6;
    bool var_9;
    const wp::int32 var_10 = 7;
    bool var_11;
    const wp::int32 var_12 = 5;
    bool var_13;
    const wp::int32 var_14 = 3;
    bool var_15;
    const wp::int32 var_16 = 3;
    bool var_17;
    bool var_18;
    bool var_19;
    bool var_20;
    bool var_21;
    //---------
    // forward
    // def _supports_multiccd(geom1: Geom, geom2: Geom, geomtype1: int, geomtype2: int) -> bool:       <L 2597>
    // has_face1 = geomtype1 == GeomType.BOX or geomtype1 == GeomType.MESH or geomtype1 == GeomType.CYLINDER       <L 2598>
    var_2 = (var_geomtype1 == var_1);
    var_0 = var_2;
    if (!var_0) {
        var_4 = (var_geomtype1 == var_3);
        var_0 = var_0 || var_4;
    }
    if (!var_0) {
        var_6 = (var_geomtype1 == var_5);
        var_0 = var_0 || var_6;
    }
    // has_face2 = geomtype2 == GeomType.BOX or geomtype2 == GeomType.MESH or geomtype2 == GeomType.CYLINDER       <L 2599>
    var_9 = (var_geomtype2 == var_8);
    var_7 = var_9;
    if (!var_7) {
        var_11 = (var_geomtype2 == var_10);
        var_7 = var_7 || var_11;
    }
    if (!var_7) {
        var_13 = (var_geomtype2 == var_12);
        var_7 = var_7 || var_13;
    }
    // has_edge1 = geomtype1 == GeomType.CAPSULE                                              <L 2600>
    var_15 = (var_geomtype1 == var_14);
    // has_edge2 = geomtype2 == GeomType.CAPSULE                                              <L 2601>
    var_17 = (var_geomtype2 == var_16);
    // return (has_face1 and has_face2) or (has_edge1 and has_face2) or (has_face1 and has_edge2)       <L 2602>
    var_19 = var_0;
    if (var_19) {
        var_19 = var_19 && var_7;
    }
    var_18 = var_19;
    if (!var_18) {
        var_20 = var_15;
        if (var_20) {
            var_20 = var_20 && var_7;
        }
        var_18 = var_18 || var_20;
    }
    if (!var_18) {
        var_21 = var_0;
        if (var_21) {
            var_21 = var_21 && var_17;
        }
        var_18 = var_18 || var_21;
    }
    return var_18;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:113
static bool _discrete_geoms_0(
    wp::int32 var_g1,
    wp::int32 var_g2)
{
    //---------
    // primal vars
    bool var_0;
    bool var_1;
    const wp::int32 var_2 = 7;
    bool var_3;
    const wp::int32 var_4 = 6;
    bool var_5;
    const wp::int32 var_6 = 1;
    bool var_7;
    bool var_8;
    const wp::int32 var_9 = 7;
    bool var_10;
    const wp::int32 var_11 = 6;
    bool var_12;
    const wp::int32 var_13 = 1;
    bool var_14;
    //---------
    // forward
    // def _discrete_geoms(g1: int, g2: int) -> bool:                                         <L 114>
    // return (g1 == GeomType.MESH or g1 == GeomType.BOX or g1 == GeomType.HFIELD) and (       <L 115>
    var_3 = (var_g1 == var_2);
    var_1 = var_3;
    if (!var_1) {
        var_5 = (var_g1 == var_4);
        var_1 = var_1 || var_5;
    }
    if (!var_1) {
        var_7 = (var_g1 == var_6);
        var_1 = var_1 || var_7;
    }
    var_0 = var_1;
    if (var_0) {
        // g2 == GeomType.MESH or g2 == GeomType.BOX or g2 == GeomType.HFIELD                 <L 116>
        var_10 = (var_g2 == var_9);
        var_8 = var_10;
        if (!var_8) {
            var_12 = (var_g2 == var_11);
            var_8 = var_8 || var_12;
        }
        if (!var_8) {
            var_14 = (var_g2 == var_13);
            var_8 = var_8 || var_14;
        }
        var_0 = var_0 && var_8;
    }
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:618
static void _gjk_support_0(
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::vec_t<3, wp::float32> var_x_k,
    wp::float32 var_x_norm,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::int32 var_n,
    bool var_is_discrete,
    SupportPoint_e82efc60 & ret_0,
    SupportPoint_e82efc60 & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    bool var_2;
    const wp::float32 var_3 = 0.0001;
    bool var_4;
    const wp::int32 var_5 = 2;
    bool var_6;
    const wp::int32 var_7 = 1;
    wp::vec_t<3, wp::float32> var_8;
    const wp::int32 var_9 = 0;
    wp::vec_t<3, wp::float32> var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::float32 var_12;
    const wp::float32 var_13 = 1e-30;
    bool var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::vec_t<3, wp::float32> var_17;
    wp::vec_t<3, wp::float32> var_18;
    wp::float32 var_19;
    const wp::float32 var_20 = 1e-15;
    bool var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32> var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 3;
    bool var_29;
    const wp::int32 var_30 = 1;
    wp::vec_t<3, wp::float32> var_31;
    const wp::int32 var_32 = 0;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<3, wp::float32> var_34;
    const wp::int32 var_35 = 2;
    wp::vec_t<3, wp::float32> var_36;
    const wp::int32 var_37 = 0;
    wp::vec_t<3, wp::float32> var_38;
    wp::vec_t<3, wp::float32> var_39;
    wp::vec_t<3, wp::float32> var_40;
    wp::float32 var_41;
    const wp::float32 var_42 = 1e-15;
    bool var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    wp::vec_t<3, wp::float32> var_46;
    wp::vec_t<3, wp::float32> var_47;
    wp::vec_t<3, wp::float32> var_48;
    wp::vec_t<3, wp::float32> var_49;
    wp::vec_t<3, wp::float32> var_50;
    wp::vec_t<3, wp::float32> var_51;
    wp::vec_t<3, wp::float32> var_52;
    wp::vec_t<3, wp::float32> var_53;
    wp::vec_t<3, wp::float32> var_54;
    wp::float32 var_55;
    wp::vec_t<3, wp::float32> var_56;
    wp::vec_t<3, wp::float32> var_57;
    wp::vec_t<3, wp::float32> var_58;
    SupportPoint_e82efc60 var_59;
    SupportPoint_e82efc60 var_60;
    //---------
    // forward
    // def _gjk_support(                                                                      <L 619>
    // dir_neg = x_k / x_norm                                                                 <L 632>
    var_0 = wp::div(var_x_k, var_x_norm);
    // x_dir = x_k                                                                            <L 633>
    var_1 = wp::copy(var_x_k);
    // if is_discrete and x_norm < 1e-4:                                                      <L 636>
    var_2 = var_is_discrete;
    if (var_2) {
        var_4 = (var_x_norm < var_3);
        var_2 = var_2 && var_4;
    }
    if (var_2) {
        // if n == 2:                                                                         <L 637>
        var_6 = (var_n == var_5);
        if (var_6) {
            // edge = simplex[1] - simplex[0]                                                 <L 638>
            var_8 = wp::extract(var_simplex, var_7);
            var_10 = wp::extract(var_simplex, var_9);
            var_11 = wp::sub(var_8, var_10);
            // edge_norm2 = wp.dot(edge, edge)                                                <L 639>
            var_12 = wp::dot(var_11, var_11);
            // if edge_norm2 > MINVAL2:                                                       <L 640>
            var_14 = (var_12 > var_13);
            if (var_14) {
                // proj = wp.dot(dir_neg, edge) / edge_norm2                                  <L 641>
                var_15 = wp::dot(var_0, var_11);
                var_16 = wp::div(var_15, var_12);
                // dir_neg = dir_neg - proj * edge                                            <L 642>
                var_17 = wp::mul(var_16, var_11);
                var_18 = wp::sub(var_0, var_17);
                // dir_norm = wp.length(dir_neg)                                              <L 643>
                var_19 = wp::length(var_18);
                // if dir_norm > MINVAL:                                                      <L 644>
                var_21 = (var_19 > var_20);
                if (var_21) {
                    // dir_neg = dir_neg / dir_norm                                           <L 645>
                    var_22 = wp::div(var_18, var_19);
                    // x_dir = x_norm * dir_neg                                               <L 646>
                    var_23 = wp::mul(var_x_norm, var_22);
                }
                var_24 = wp::where(var_21, var_22, var_18);
                var_25 = wp::where(var_21, var_23, var_1);
            }
            var_26 = wp::where(var_14, var_24, var_0);
            var_27 = wp::where(var_14, var_25, var_1);
        }
        else {
            // elif n == 3:                                                                   <L 647>
            var_29 = (var_n == var_28);
            if (var_29) {
                // e1 = simplex[1] - simplex[0]                                               <L 648>
                var_31 = wp::extract(var_simplex, var_30);
                var_33 = wp::extract(var_simplex, var_32);
                var_34 = wp::sub(var_31, var_33);
                // e2 = simplex[2] - simplex[0]                                               <L 649>
                var_36 = wp::extract(var_simplex, var_35);
                var_38 = wp::extract(var_simplex, var_37);
                var_39 = wp::sub(var_36, var_38);
                // normal = wp.cross(e1, e2)                                                  <L 650>
                var_40 = wp::cross(var_34, var_39);
                // normal_norm = wp.length(normal)                                            <L 651>
                var_41 = wp::length(var_40);
                // if normal_norm > MINVAL:                                                   <L 652>
                var_43 = (var_41 > var_42);
                if (var_43) {
                    // dir_neg = wp.sign(wp.dot(dir_neg, normal)) * normal / normal_norm       <L 653>
                    var_44 = wp::dot(var_0, var_40);
                    var_45 = wp::sign(var_44);
                    var_46 = wp::mul(var_45, var_40);
                    var_47 = wp::div(var_46, var_41);
                    // x_dir = x_norm * dir_neg                                               <L 654>
                    var_48 = wp::mul(var_x_norm, var_47);
                }
                var_49 = wp::where(var_43, var_47, var_0);
                var_50 = wp::where(var_43, var_48, var_1);
            }
            var_51 = wp::where(var_29, var_49, var_0);
            var_52 = wp::where(var_29, var_50, var_1);
        }
        var_53 = wp::where(var_6, var_26, var_51);
        var_54 = wp::where(var_6, var_27, var_52);
        var_55 = wp::where(var_6, var_20, var_42);
    }
    var_56 = wp::where(var_2, var_53, var_0);
    var_57 = wp::where(var_2, var_54, var_1);
    // sp1 = support(geom1, geomtype1, -dir_neg)                                              <L 656>
    var_58 = wp::neg(var_56);
    var_59 = support_0(var_geom1, var_geomtype1, var_58);
    // sp2 = support(geom2, geomtype2, dir_neg)                                               <L 657>
    var_60 = support_0(var_geom2, var_geomtype2, var_56);
    // return sp1, sp2, x_dir                                                                 <L 658>
    ret_0 = var_59;
    ret_1 = var_60;
    ret_2 = var_57;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:316
static wp::float32 _det3_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::float32 var_1;
    //---------
    // forward
    // def _det3(v1: wp.vec3, v2: wp.vec3, v3: wp.vec3) -> float:                             <L 317>
    // return wp.dot(v1, wp.cross(v2, v3))                                                    <L 318>
    var_0 = wp::cross(var_v2, var_v3);
    var_1 = wp::dot(var_v1, var_0);
    return var_1;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:321
static wp::int32 _same_sign_0(
    wp::float32 var_a,
    wp::float32 var_b)
{
    //---------
    // primal vars
    bool var_0;
    const wp::float32 var_1 = 0.0;
    bool var_2;
    const wp::float32 var_3 = 0.0;
    bool var_4;
    const wp::int32 var_5 = 1;
    bool var_6;
    const wp::float32 var_7 = 0.0;
    bool var_8;
    const wp::float32 var_9 = 0.0;
    bool var_10;
    const wp::int32 var_11 = -1;
    const wp::int32 var_12 = 0;
    //---------
    // forward
    // def _same_sign(a: float, b: float) -> int:                                             <L 322>
    // if a > 0.0 and b > 0.0:                                                                <L 323>
    var_2 = (var_a > var_1);
    var_0 = var_2;
    if (var_0) {
        var_4 = (var_b > var_3);
        var_0 = var_0 && var_4;
    }
    if (var_0) {
        // return 1                                                                           <L 324>
        return var_5;
    }
    // if a < 0.0 and b < 0.0:                                                                <L 325>
    var_8 = (var_a < var_7);
    var_6 = var_8;
    if (var_6) {
        var_10 = (var_b < var_9);
        var_6 = var_6 && var_10;
    }
    if (var_6) {
        // return -1                                                                          <L 326>
        return var_11;
    }
    // return 0                                                                               <L 327>
    return var_12;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:337
static void _project_origin_plane_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::int32 & ret_1)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    const wp::float32 var_8 = 0.0;
    bool var_9;
    const wp::int32 var_10 = 1;
    bool var_11;
    const wp::float32 var_12 = 0.0;
    bool var_13;
    const wp::float32 var_14 = 1e-15;
    bool var_15;
    wp::float32 var_16;
    wp::vec_t<3, wp::float32> var_17;
    const wp::int32 var_18 = 0;
    wp::vec_t<3, wp::float32> var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    const wp::float32 var_22 = 0.0;
    bool var_23;
    const wp::int32 var_24 = 1;
    bool var_25;
    const wp::float32 var_26 = 0.0;
    bool var_27;
    bool var_28;
    wp::float32 var_29;
    wp::vec_t<3, wp::float32> var_30;
    const wp::int32 var_31 = 0;
    wp::vec_t<3, wp::float32> var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::vec_t<3, wp::float32> var_36;
    const wp::int32 var_37 = 0;
    //---------
    // forward
    // def _project_origin_plane(v1: wp.vec3, v2: wp.vec3, v3: wp.vec3) -> Tuple[wp.vec3, int]:       <L 338>
    // z = wp.vec3(0.0)                                                                       <L 339>
    var_1 = wp::vec_t<3, wp::float32>(var_0);
    // diff21 = v2 - v1                                                                       <L 340>
    var_2 = wp::sub(var_v2, var_v1);
    // diff31 = v3 - v1                                                                       <L 341>
    var_3 = wp::sub(var_v3, var_v1);
    // diff32 = v3 - v2                                                                       <L 342>
    var_4 = wp::sub(var_v3, var_v2);
    // n = wp.cross(diff32, diff21)                                                           <L 345>
    var_5 = wp::cross(var_4, var_2);
    // nv = wp.dot(n, v2)                                                                     <L 346>
    var_6 = wp::dot(var_5, var_v2);
    // nn = wp.dot(n, n)                                                                      <L 347>
    var_7 = wp::dot(var_5, var_5);
    // if nn == 0.0:                                                                          <L 348>
    var_9 = (var_7 == var_8);
    if (var_9) {
        // return z, 1                                                                        <L 349>
        ret_0 = var_1;
        ret_1 = var_10;
        return;
    }
    // if nv != 0.0 and nn > MINVAL:                                                          <L 350>
    var_13 = (var_6 != var_12);
    var_11 = var_13;
    if (var_11) {
        var_15 = (var_7 > var_14);
        var_11 = var_11 && var_15;
    }
    if (var_11) {
        // return (nv / nn) * n, 0                                                            <L 351>
        var_16 = wp::div(var_6, var_7);
        var_17 = wp::mul(var_16, var_5);
        ret_0 = var_17;
        ret_1 = var_18;
        return;
    }
    // n = wp.cross(diff21, diff31)                                                           <L 354>
    var_19 = wp::cross(var_2, var_3);
    // nv = wp.dot(n, v1)                                                                     <L 355>
    var_20 = wp::dot(var_19, var_v1);
    // nn = wp.dot(n, n)                                                                      <L 356>
    var_21 = wp::dot(var_19, var_19);
    // if nn == 0.0:                                                                          <L 357>
    var_23 = (var_21 == var_22);
    if (var_23) {
        // return z, 1                                                                        <L 358>
        ret_0 = var_1;
        ret_1 = var_24;
        return;
    }
    // if nv != 0.0 and nn > MINVAL:                                                          <L 359>
    var_27 = (var_20 != var_26);
    var_25 = var_27;
    if (var_25) {
        var_28 = (var_21 > var_14);
        var_25 = var_25 && var_28;
    }
    if (var_25) {
        // return (nv / nn) * n, 0                                                            <L 360>
        var_29 = wp::div(var_20, var_21);
        var_30 = wp::mul(var_29, var_19);
        ret_0 = var_30;
        ret_1 = var_31;
        return;
    }
    // n = wp.cross(diff31, diff32)                                                           <L 363>
    var_32 = wp::cross(var_3, var_4);
    // nv = wp.dot(n, v3)                                                                     <L 364>
    var_33 = wp::dot(var_32, var_v3);
    // nn = wp.dot(n, n)                                                                      <L 365>
    var_34 = wp::dot(var_32, var_32);
    // return (nv / nn) * n, 0                                                                <L 366>
    var_35 = wp::div(var_33, var_34);
    var_36 = wp::mul(var_35, var_32);
    ret_0 = var_36;
    ret_1 = var_37;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:330
static wp::vec_t<3, wp::float32> _project_origin_line_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<3, wp::float32> var_6;
    //---------
    // forward
    // def _project_origin_line(v1: wp.vec3, v2: wp.vec3) -> wp.vec3:                         <L 331>
    // diff = v2 - v1                                                                         <L 332>
    var_0 = wp::sub(var_v2, var_v1);
    // scl = -(wp.dot(v2, diff) / wp.dot(diff, diff))                                         <L 333>
    var_1 = wp::dot(var_v2, var_0);
    var_2 = wp::dot(var_0, var_0);
    var_3 = wp::div(var_1, var_2);
    var_4 = wp::neg(var_3);
    // return v2 + scl * diff                                                                 <L 334>
    var_5 = wp::mul(var_4, var_0);
    var_6 = wp::add(var_v2, var_5);
    return var_6;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:590
static wp::vec_t<2, wp::float32> _S1D_0(
    wp::vec_t<3, wp::float32> var_s1,
    wp::vec_t<3, wp::float32> var_s2)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 0;
    wp::float32 var_4;
    wp::float32 var_5;
    const wp::int32 var_6 = 0;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    bool var_14;
    wp::float32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    wp::int32 var_18;
    const wp::int32 var_19 = 2;
    wp::float32 var_20;
    const wp::int32 var_21 = 2;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    bool var_26;
    wp::float32 var_27;
    const wp::int32 var_28 = 2;
    wp::float32 var_29;
    wp::int32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    bool var_37;
    wp::int32 var_38;
    wp::int32 var_39;
    wp::float32 var_40;
    wp::float32 var_41;
    wp::vec_t<2, wp::float32> var_42;
    const wp::float32 var_43 = 0.0;
    const wp::float32 var_44 = 1.0;
    wp::vec_t<2, wp::float32> var_45;
    //---------
    // forward
    // def _S1D(s1: wp.vec3, s2: wp.vec3) -> wp.vec2:                                         <L 591>
    // p_o = _project_origin_line(s1, s2)                                                     <L 593>
    var_0 = _project_origin_line_0(var_s1, var_s2);
    // mu_max = s1[0] - s2[0]                                                                 <L 596>
    var_2 = wp::extract(var_s1, var_1);
    var_4 = wp::extract(var_s2, var_3);
    var_5 = wp::sub(var_2, var_4);
    // index = 0                                                                              <L 597>
    // mu = s1[1] - s2[1]                                                                     <L 599>
    var_8 = wp::extract(var_s1, var_7);
    var_10 = wp::extract(var_s2, var_9);
    var_11 = wp::sub(var_8, var_10);
    // if wp.abs(mu) >= wp.abs(mu_max):                                                       <L 600>
    var_12 = wp::abs(var_11);
    var_13 = wp::abs(var_5);
    var_14 = (var_12 >= var_13);
    if (var_14) {
        // mu_max = mu                                                                        <L 601>
        var_15 = wp::copy(var_11);
        // index = 1                                                                          <L 602>
    }
    var_17 = wp::where(var_14, var_15, var_5);
    var_18 = wp::where(var_14, var_16, var_6);
    // mu = s1[2] - s2[2]                                                                     <L 604>
    var_20 = wp::extract(var_s1, var_19);
    var_22 = wp::extract(var_s2, var_21);
    var_23 = wp::sub(var_20, var_22);
    // if wp.abs(mu) >= wp.abs(mu_max):                                                       <L 605>
    var_24 = wp::abs(var_23);
    var_25 = wp::abs(var_17);
    var_26 = (var_24 >= var_25);
    if (var_26) {
        // mu_max = mu                                                                        <L 606>
        var_27 = wp::copy(var_23);
        // index = 2                                                                          <L 607>
    }
    var_29 = wp::where(var_26, var_27, var_17);
    var_30 = wp::where(var_26, var_28, var_18);
    // C1 = p_o[index] - s2[index]                                                            <L 609>
    var_31 = wp::extract(var_0, var_30);
    var_32 = wp::extract(var_s2, var_30);
    var_33 = wp::sub(var_31, var_32);
    // C2 = s1[index] - p_o[index]                                                            <L 610>
    var_34 = wp::extract(var_s1, var_30);
    var_35 = wp::extract(var_0, var_30);
    var_36 = wp::sub(var_34, var_35);
    // if _same_sign(mu_max, C1) and _same_sign(mu_max, C2):                                  <L 613>
    var_38 = _same_sign_0(var_29, var_33);
    var_37 = var_38;
    if (var_37) {
        var_39 = _same_sign_0(var_29, var_36);
        var_37 = var_37 && var_39;
    }
    if (var_37) {
        // return wp.vec2(C1 / mu_max, C2 / mu_max)                                           <L 614>
        var_40 = wp::div(var_33, var_29);
        var_41 = wp::div(var_36, var_29);
        var_42 = wp::vec_t<2, wp::float32>(var_40, var_41);
        return var_42;
    }
    // return wp.vec2(0.0, 1.0)                                                               <L 615>
    var_45 = wp::vec_t<2, wp::float32>(var_43, var_44);
    return var_45;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:445
static wp::vec_t<3, wp::float32> _S2D_0(
    wp::vec_t<3, wp::float32> var_s1,
    wp::vec_t<3, wp::float32> var_s2,
    wp::vec_t<3, wp::float32> var_s3)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::vec_t<2, wp::float32> var_3;
    const wp::int32 var_4 = 0;
    wp::float32 var_5;
    const wp::int32 var_6 = 1;
    wp::float32 var_7;
    const wp::float32 var_8 = 0.0;
    wp::vec_t<3, wp::float32> var_9;
    const wp::int32 var_10 = 1;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 2;
    wp::float32 var_16;
    const wp::int32 var_17 = 1;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    const wp::int32 var_21 = 1;
    wp::float32 var_22;
    const wp::int32 var_23 = 2;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 2;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    const wp::int32 var_33 = 1;
    wp::float32 var_34;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 2;
    wp::float32 var_40;
    const wp::int32 var_41 = 1;
    wp::float32 var_42;
    wp::float32 var_43;
    wp::float32 var_44;
    const wp::int32 var_45 = 0;
    wp::float32 var_46;
    const wp::int32 var_47 = 2;
    wp::float32 var_48;
    wp::float32 var_49;
    const wp::int32 var_50 = 2;
    wp::float32 var_51;
    const wp::int32 var_52 = 0;
    wp::float32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    const wp::int32 var_56 = 0;
    wp::float32 var_57;
    const wp::int32 var_58 = 2;
    wp::float32 var_59;
    wp::float32 var_60;
    wp::float32 var_61;
    const wp::int32 var_62 = 2;
    wp::float32 var_63;
    const wp::int32 var_64 = 0;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    const wp::int32 var_68 = 0;
    wp::float32 var_69;
    const wp::int32 var_70 = 2;
    wp::float32 var_71;
    wp::float32 var_72;
    wp::float32 var_73;
    const wp::int32 var_74 = 2;
    wp::float32 var_75;
    const wp::int32 var_76 = 0;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    const wp::int32 var_80 = 0;
    wp::float32 var_81;
    const wp::int32 var_82 = 1;
    wp::float32 var_83;
    wp::float32 var_84;
    const wp::int32 var_85 = 1;
    wp::float32 var_86;
    const wp::int32 var_87 = 0;
    wp::float32 var_88;
    wp::float32 var_89;
    wp::float32 var_90;
    const wp::int32 var_91 = 0;
    wp::float32 var_92;
    const wp::int32 var_93 = 1;
    wp::float32 var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    const wp::int32 var_97 = 1;
    wp::float32 var_98;
    const wp::int32 var_99 = 0;
    wp::float32 var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    const wp::int32 var_103 = 0;
    wp::float32 var_104;
    const wp::int32 var_105 = 1;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float32 var_108;
    const wp::int32 var_109 = 1;
    wp::float32 var_110;
    const wp::int32 var_111 = 0;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    const wp::float32 var_115 = 0.0;
    const wp::float32 var_116 = 0.0;
    wp::vec_t<2, wp::float32> var_117;
    const wp::float32 var_118 = 0.0;
    wp::vec_t<2, wp::float32> var_119;
    const wp::float32 var_120 = 0.0;
    wp::vec_t<2, wp::float32> var_121;
    const wp::float32 var_122 = 0.0;
    wp::vec_t<2, wp::float32> var_123;
    wp::float32 var_124;
    wp::float32 var_125;
    wp::float32 var_126;
    bool var_127;
    bool var_128;
    bool var_129;
    wp::float32 var_130;
    const wp::int32 var_131 = 1;
    wp::float32 var_132;
    const wp::int32 var_133 = 0;
    const wp::int32 var_134 = 2;
    wp::float32 var_135;
    const wp::int32 var_136 = 1;
    const wp::int32 var_137 = 1;
    wp::float32 var_138;
    const wp::int32 var_139 = 0;
    const wp::int32 var_140 = 2;
    wp::float32 var_141;
    const wp::int32 var_142 = 1;
    const wp::int32 var_143 = 1;
    wp::float32 var_144;
    const wp::int32 var_145 = 0;
    const wp::int32 var_146 = 2;
    wp::float32 var_147;
    const wp::int32 var_148 = 1;
    const wp::int32 var_149 = 1;
    wp::float32 var_150;
    const wp::int32 var_151 = 0;
    const wp::int32 var_152 = 2;
    wp::float32 var_153;
    const wp::int32 var_154 = 1;
    bool var_155;
    wp::float32 var_156;
    const wp::int32 var_157 = 0;
    wp::float32 var_158;
    const wp::int32 var_159 = 0;
    const wp::int32 var_160 = 2;
    wp::float32 var_161;
    const wp::int32 var_162 = 1;
    const wp::int32 var_163 = 0;
    wp::float32 var_164;
    const wp::int32 var_165 = 0;
    const wp::int32 var_166 = 2;
    wp::float32 var_167;
    const wp::int32 var_168 = 1;
    const wp::int32 var_169 = 0;
    wp::float32 var_170;
    const wp::int32 var_171 = 0;
    const wp::int32 var_172 = 2;
    wp::float32 var_173;
    const wp::int32 var_174 = 1;
    const wp::int32 var_175 = 0;
    wp::float32 var_176;
    const wp::int32 var_177 = 0;
    const wp::int32 var_178 = 2;
    wp::float32 var_179;
    const wp::int32 var_180 = 1;
    wp::float32 var_181;
    const wp::int32 var_182 = 0;
    wp::float32 var_183;
    const wp::int32 var_184 = 0;
    const wp::int32 var_185 = 1;
    wp::float32 var_186;
    const wp::int32 var_187 = 1;
    const wp::int32 var_188 = 0;
    wp::float32 var_189;
    const wp::int32 var_190 = 0;
    const wp::int32 var_191 = 1;
    wp::float32 var_192;
    const wp::int32 var_193 = 1;
    const wp::int32 var_194 = 0;
    wp::float32 var_195;
    const wp::int32 var_196 = 0;
    const wp::int32 var_197 = 1;
    wp::float32 var_198;
    const wp::int32 var_199 = 1;
    const wp::int32 var_200 = 0;
    wp::float32 var_201;
    const wp::int32 var_202 = 0;
    const wp::int32 var_203 = 1;
    wp::float32 var_204;
    const wp::int32 var_205 = 1;
    wp::float32 var_206;
    wp::float32 var_207;
    const wp::int32 var_208 = 0;
    wp::float32 var_209;
    const wp::int32 var_210 = 1;
    wp::float32 var_211;
    wp::float32 var_212;
    const wp::int32 var_213 = 1;
    wp::float32 var_214;
    const wp::int32 var_215 = 0;
    wp::float32 var_216;
    wp::float32 var_217;
    wp::float32 var_218;
    const wp::int32 var_219 = 0;
    wp::float32 var_220;
    const wp::int32 var_221 = 1;
    wp::float32 var_222;
    wp::float32 var_223;
    wp::float32 var_224;
    const wp::int32 var_225 = 0;
    wp::float32 var_226;
    const wp::int32 var_227 = 1;
    wp::float32 var_228;
    wp::float32 var_229;
    wp::float32 var_230;
    const wp::int32 var_231 = 1;
    wp::float32 var_232;
    const wp::int32 var_233 = 0;
    wp::float32 var_234;
    wp::float32 var_235;
    wp::float32 var_236;
    const wp::int32 var_237 = 0;
    wp::float32 var_238;
    const wp::int32 var_239 = 1;
    wp::float32 var_240;
    wp::float32 var_241;
    wp::float32 var_242;
    const wp::int32 var_243 = 0;
    wp::float32 var_244;
    const wp::int32 var_245 = 1;
    wp::float32 var_246;
    wp::float32 var_247;
    const wp::int32 var_248 = 1;
    wp::float32 var_249;
    const wp::int32 var_250 = 0;
    wp::float32 var_251;
    wp::float32 var_252;
    wp::float32 var_253;
    const wp::int32 var_254 = 0;
    wp::float32 var_255;
    const wp::int32 var_256 = 1;
    wp::float32 var_257;
    wp::float32 var_258;
    wp::float32 var_259;
    const wp::int32 var_260 = 0;
    wp::float32 var_261;
    const wp::int32 var_262 = 1;
    wp::float32 var_263;
    wp::float32 var_264;
    wp::float32 var_265;
    const wp::int32 var_266 = 1;
    wp::float32 var_267;
    const wp::int32 var_268 = 0;
    wp::float32 var_269;
    wp::float32 var_270;
    wp::float32 var_271;
    const wp::int32 var_272 = 0;
    wp::float32 var_273;
    const wp::int32 var_274 = 1;
    wp::float32 var_275;
    wp::float32 var_276;
    wp::float32 var_277;
    const wp::int32 var_278 = 0;
    wp::float32 var_279;
    const wp::int32 var_280 = 1;
    wp::float32 var_281;
    wp::float32 var_282;
    const wp::int32 var_283 = 1;
    wp::float32 var_284;
    const wp::int32 var_285 = 0;
    wp::float32 var_286;
    wp::float32 var_287;
    wp::float32 var_288;
    const wp::int32 var_289 = 0;
    wp::float32 var_290;
    const wp::int32 var_291 = 1;
    wp::float32 var_292;
    wp::float32 var_293;
    wp::float32 var_294;
    const wp::int32 var_295 = 0;
    wp::float32 var_296;
    const wp::int32 var_297 = 1;
    wp::float32 var_298;
    wp::float32 var_299;
    wp::float32 var_300;
    const wp::int32 var_301 = 1;
    wp::float32 var_302;
    const wp::int32 var_303 = 0;
    wp::float32 var_304;
    wp::float32 var_305;
    wp::float32 var_306;
    const wp::int32 var_307 = 0;
    wp::float32 var_308;
    const wp::int32 var_309 = 1;
    wp::float32 var_310;
    wp::float32 var_311;
    wp::float32 var_312;
    wp::int32 var_313;
    wp::int32 var_314;
    wp::int32 var_315;
    bool var_316;
    wp::float32 var_317;
    wp::float32 var_318;
    wp::float32 var_319;
    wp::vec_t<3, wp::float32> var_320;
    const wp::float32 var_321 = 1e+30;
    wp::float32 var_322;
    const wp::float32 var_323 = 0.0;
    const wp::float32 var_324 = 0.0;
    const wp::float32 var_325 = 0.0;
    wp::vec_t<3, wp::float32> var_326;
    bool var_327;
    wp::vec_t<2, wp::float32> var_328;
    const wp::int32 var_329 = 0;
    wp::float32 var_330;
    wp::vec_t<3, wp::float32> var_331;
    const wp::int32 var_332 = 1;
    wp::float32 var_333;
    wp::vec_t<3, wp::float32> var_334;
    wp::vec_t<3, wp::float32> var_335;
    wp::float32 var_336;
    const wp::float32 var_337 = 0.0;
    const wp::int32 var_338 = 0;
    const wp::int32 var_339 = 0;
    wp::float32 var_340;
    const wp::int32 var_341 = 1;
    const wp::int32 var_342 = 1;
    wp::float32 var_343;
    const wp::int32 var_344 = 2;
    wp::float32 var_345;
    wp::float32 var_346;
    bool var_347;
    wp::vec_t<2, wp::float32> var_348;
    const wp::int32 var_349 = 0;
    wp::float32 var_350;
    wp::vec_t<3, wp::float32> var_351;
    const wp::int32 var_352 = 1;
    wp::float32 var_353;
    wp::vec_t<3, wp::float32> var_354;
    wp::vec_t<3, wp::float32> var_355;
    wp::float32 var_356;
    bool var_357;
    const wp::int32 var_358 = 0;
    wp::float32 var_359;
    const wp::int32 var_360 = 0;
    const wp::float32 var_361 = 0.0;
    const wp::int32 var_362 = 1;
    const wp::int32 var_363 = 1;
    wp::float32 var_364;
    const wp::int32 var_365 = 2;
    wp::float32 var_366;
    wp::float32 var_367;
    wp::float32 var_368;
    wp::vec_t<2, wp::float32> var_369;
    wp::vec_t<3, wp::float32> var_370;
    wp::float32 var_371;
    bool var_372;
    wp::vec_t<2, wp::float32> var_373;
    const wp::int32 var_374 = 0;
    wp::float32 var_375;
    wp::vec_t<3, wp::float32> var_376;
    const wp::int32 var_377 = 1;
    wp::float32 var_378;
    wp::vec_t<3, wp::float32> var_379;
    wp::vec_t<3, wp::float32> var_380;
    wp::float32 var_381;
    bool var_382;
    const wp::int32 var_383 = 0;
    wp::float32 var_384;
    const wp::int32 var_385 = 0;
    const wp::int32 var_386 = 1;
    wp::float32 var_387;
    const wp::int32 var_388 = 1;
    const wp::float32 var_389 = 0.0;
    const wp::int32 var_390 = 2;
    wp::vec_t<2, wp::float32> var_391;
    wp::vec_t<3, wp::float32> var_392;
    wp::float32 var_393;
    //---------
    // forward
    // def _S2D(s1: wp.vec3, s2: wp.vec3, s3: wp.vec3) -> wp.vec3:                            <L 446>
    // p_o, ret = _project_origin_plane(s1, s2, s3)                                           <L 448>
    _project_origin_plane_0(var_s1, var_s2, var_s3, var_0, var_1);
    // if ret:                                                                                <L 449>
    var_2 = wp::copy(var_1);
    if (var_2) {
        // v = _S1D(s1, s2)                                                                   <L 450>
        var_3 = _S1D_0(var_s1, var_s2);
        // return wp.vec3(v[0], v[1], 0.0)                                                    <L 451>
        var_5 = wp::extract(var_3, var_4);
        var_7 = wp::extract(var_3, var_6);
        var_9 = wp::vec_t<3, wp::float32>(var_5, var_7, var_8);
        return var_9;
    }
    // M_14 = s2[1] * s3[2] - s2[2] * s3[1] - s1[1] * s3[2] + s1[2] * s3[1] + s1[1] * s2[2] - s1[2] * s2[1]       <L 458>
    var_11 = wp::extract(var_s2, var_10);
    var_13 = wp::extract(var_s3, var_12);
    var_14 = wp::mul(var_11, var_13);
    var_16 = wp::extract(var_s2, var_15);
    var_18 = wp::extract(var_s3, var_17);
    var_19 = wp::mul(var_16, var_18);
    var_20 = wp::sub(var_14, var_19);
    var_22 = wp::extract(var_s1, var_21);
    var_24 = wp::extract(var_s3, var_23);
    var_25 = wp::mul(var_22, var_24);
    var_26 = wp::sub(var_20, var_25);
    var_28 = wp::extract(var_s1, var_27);
    var_30 = wp::extract(var_s3, var_29);
    var_31 = wp::mul(var_28, var_30);
    var_32 = wp::add(var_26, var_31);
    var_34 = wp::extract(var_s1, var_33);
    var_36 = wp::extract(var_s2, var_35);
    var_37 = wp::mul(var_34, var_36);
    var_38 = wp::add(var_32, var_37);
    var_40 = wp::extract(var_s1, var_39);
    var_42 = wp::extract(var_s2, var_41);
    var_43 = wp::mul(var_40, var_42);
    var_44 = wp::sub(var_38, var_43);
    // M_24 = s2[0] * s3[2] - s2[2] * s3[0] - s1[0] * s3[2] + s1[2] * s3[0] + s1[0] * s2[2] - s1[2] * s2[0]       <L 459>
    var_46 = wp::extract(var_s2, var_45);
    var_48 = wp::extract(var_s3, var_47);
    var_49 = wp::mul(var_46, var_48);
    var_51 = wp::extract(var_s2, var_50);
    var_53 = wp::extract(var_s3, var_52);
    var_54 = wp::mul(var_51, var_53);
    var_55 = wp::sub(var_49, var_54);
    var_57 = wp::extract(var_s1, var_56);
    var_59 = wp::extract(var_s3, var_58);
    var_60 = wp::mul(var_57, var_59);
    var_61 = wp::sub(var_55, var_60);
    var_63 = wp::extract(var_s1, var_62);
    var_65 = wp::extract(var_s3, var_64);
    var_66 = wp::mul(var_63, var_65);
    var_67 = wp::add(var_61, var_66);
    var_69 = wp::extract(var_s1, var_68);
    var_71 = wp::extract(var_s2, var_70);
    var_72 = wp::mul(var_69, var_71);
    var_73 = wp::add(var_67, var_72);
    var_75 = wp::extract(var_s1, var_74);
    var_77 = wp::extract(var_s2, var_76);
    var_78 = wp::mul(var_75, var_77);
    var_79 = wp::sub(var_73, var_78);
    // M_34 = s2[0] * s3[1] - s2[1] * s3[0] - s1[0] * s3[1] + s1[1] * s3[0] + s1[0] * s2[1] - s1[1] * s2[0]       <L 460>
    var_81 = wp::extract(var_s2, var_80);
    var_83 = wp::extract(var_s3, var_82);
    var_84 = wp::mul(var_81, var_83);
    var_86 = wp::extract(var_s2, var_85);
    var_88 = wp::extract(var_s3, var_87);
    var_89 = wp::mul(var_86, var_88);
    var_90 = wp::sub(var_84, var_89);
    var_92 = wp::extract(var_s1, var_91);
    var_94 = wp::extract(var_s3, var_93);
    var_95 = wp::mul(var_92, var_94);
    var_96 = wp::sub(var_90, var_95);
    var_98 = wp::extract(var_s1, var_97);
    var_100 = wp::extract(var_s3, var_99);
    var_101 = wp::mul(var_98, var_100);
    var_102 = wp::add(var_96, var_101);
    var_104 = wp::extract(var_s1, var_103);
    var_106 = wp::extract(var_s2, var_105);
    var_107 = wp::mul(var_104, var_106);
    var_108 = wp::add(var_102, var_107);
    var_110 = wp::extract(var_s1, var_109);
    var_112 = wp::extract(var_s2, var_111);
    var_113 = wp::mul(var_110, var_112);
    var_114 = wp::sub(var_108, var_113);
    // M_max = 0.0                                                                            <L 463>
    // s1_2D = wp.vec2(0.0)                                                                   <L 464>
    var_117 = wp::vec_t<2, wp::float32>(var_116);
    // s2_2D = wp.vec2(0.0)                                                                   <L 465>
    var_119 = wp::vec_t<2, wp::float32>(var_118);
    // s3_2D = wp.vec2(0.0)                                                                   <L 466>
    var_121 = wp::vec_t<2, wp::float32>(var_120);
    // p_o_2D = wp.vec2(0.0)                                                                  <L 467>
    var_123 = wp::vec_t<2, wp::float32>(var_122);
    // mu1 = wp.abs(M_14)                                                                     <L 469>
    var_124 = wp::abs(var_44);
    // mu2 = wp.abs(M_24)                                                                     <L 470>
    var_125 = wp::abs(var_79);
    // mu3 = wp.abs(M_34)                                                                     <L 471>
    var_126 = wp::abs(var_114);
    // if mu1 >= mu2 and mu1 >= mu3:                                                          <L 473>
    var_128 = (var_124 >= var_125);
    var_127 = var_128;
    if (var_127) {
        var_129 = (var_124 >= var_126);
        var_127 = var_127 && var_129;
    }
    if (var_127) {
        // M_max = M_14                                                                       <L 474>
        var_130 = wp::copy(var_44);
        // s1_2D[0] = s1[1]                                                                   <L 475>
        var_132 = wp::extract(var_s1, var_131);
        wp::assign_inplace(var_117, var_133, var_132);
        // s1_2D[1] = s1[2]                                                                   <L 476>
        var_135 = wp::extract(var_s1, var_134);
        wp::assign_inplace(var_117, var_136, var_135);
        // s2_2D[0] = s2[1]                                                                   <L 478>
        var_138 = wp::extract(var_s2, var_137);
        wp::assign_inplace(var_119, var_139, var_138);
        // s2_2D[1] = s2[2]                                                                   <L 479>
        var_141 = wp::extract(var_s2, var_140);
        wp::assign_inplace(var_119, var_142, var_141);
        // s3_2D[0] = s3[1]                                                                   <L 481>
        var_144 = wp::extract(var_s3, var_143);
        wp::assign_inplace(var_121, var_145, var_144);
        // s3_2D[1] = s3[2]                                                                   <L 482>
        var_147 = wp::extract(var_s3, var_146);
        wp::assign_inplace(var_121, var_148, var_147);
        // p_o_2D[0] = p_o[1]                                                                 <L 484>
        var_150 = wp::extract(var_0, var_149);
        wp::assign_inplace(var_123, var_151, var_150);
        // p_o_2D[1] = p_o[2]                                                                 <L 485>
        var_153 = wp::extract(var_0, var_152);
        wp::assign_inplace(var_123, var_154, var_153);
    }
    else {
        // elif mu2 >= mu3:                                                                   <L 486>
        var_155 = (var_125 >= var_126);
        if (var_155) {
            // M_max = M_24                                                                   <L 487>
            var_156 = wp::copy(var_79);
            // s1_2D[0] = s1[0]                                                               <L 488>
            var_158 = wp::extract(var_s1, var_157);
            wp::assign_inplace(var_117, var_159, var_158);
            // s1_2D[1] = s1[2]                                                               <L 489>
            var_161 = wp::extract(var_s1, var_160);
            wp::assign_inplace(var_117, var_162, var_161);
            // s2_2D[0] = s2[0]                                                               <L 491>
            var_164 = wp::extract(var_s2, var_163);
            wp::assign_inplace(var_119, var_165, var_164);
            // s2_2D[1] = s2[2]                                                               <L 492>
            var_167 = wp::extract(var_s2, var_166);
            wp::assign_inplace(var_119, var_168, var_167);
            // s3_2D[0] = s3[0]                                                               <L 494>
            var_170 = wp::extract(var_s3, var_169);
            wp::assign_inplace(var_121, var_171, var_170);
            // s3_2D[1] = s3[2]                                                               <L 495>
            var_173 = wp::extract(var_s3, var_172);
            wp::assign_inplace(var_121, var_174, var_173);
            // p_o_2D[0] = p_o[0]                                                             <L 497>
            var_176 = wp::extract(var_0, var_175);
            wp::assign_inplace(var_123, var_177, var_176);
            // p_o_2D[1] = p_o[2]                                                             <L 498>
            var_179 = wp::extract(var_0, var_178);
            wp::assign_inplace(var_123, var_180, var_179);
        }
        else {
            // M_max = M_34                                                                   <L 500>
            var_181 = wp::copy(var_114);
            // s1_2D[0] = s1[0]                                                               <L 501>
            var_183 = wp::extract(var_s1, var_182);
            wp::assign_inplace(var_117, var_184, var_183);
            // s1_2D[1] = s1[1]                                                               <L 502>
            var_186 = wp::extract(var_s1, var_185);
            wp::assign_inplace(var_117, var_187, var_186);
            // s2_2D[0] = s2[0]                                                               <L 504>
            var_189 = wp::extract(var_s2, var_188);
            wp::assign_inplace(var_119, var_190, var_189);
            // s2_2D[1] = s2[1]                                                               <L 505>
            var_192 = wp::extract(var_s2, var_191);
            wp::assign_inplace(var_119, var_193, var_192);
            // s3_2D[0] = s3[0]                                                               <L 507>
            var_195 = wp::extract(var_s3, var_194);
            wp::assign_inplace(var_121, var_196, var_195);
            // s3_2D[1] = s3[1]                                                               <L 508>
            var_198 = wp::extract(var_s3, var_197);
            wp::assign_inplace(var_121, var_199, var_198);
            // p_o_2D[0] = p_o[0]                                                             <L 510>
            var_201 = wp::extract(var_0, var_200);
            wp::assign_inplace(var_123, var_202, var_201);
            // p_o_2D[1] = p_o[1]                                                             <L 511>
            var_204 = wp::extract(var_0, var_203);
            wp::assign_inplace(var_123, var_205, var_204);
        }
        var_206 = wp::where(var_155, var_156, var_181);
    }
    var_207 = wp::where(var_127, var_130, var_206);
    // C31 = (                                                                                <L 519>
    // p_o_2D[0] * s2_2D[1]                                                                   <L 520>
    var_209 = wp::extract(var_123, var_208);
    var_211 = wp::extract(var_119, var_210);
    var_212 = wp::mul(var_209, var_211);
    // + p_o_2D[1] * s3_2D[0]                                                                 <L 521>
    var_214 = wp::extract(var_123, var_213);
    var_216 = wp::extract(var_121, var_215);
    var_217 = wp::mul(var_214, var_216);
    var_218 = wp::add(var_212, var_217);
    // + s2_2D[0] * s3_2D[1]                                                                  <L 522>
    var_220 = wp::extract(var_119, var_219);
    var_222 = wp::extract(var_121, var_221);
    var_223 = wp::mul(var_220, var_222);
    var_224 = wp::add(var_218, var_223);
    // - p_o_2D[0] * s3_2D[1]                                                                 <L 523>
    var_226 = wp::extract(var_123, var_225);
    var_228 = wp::extract(var_121, var_227);
    var_229 = wp::mul(var_226, var_228);
    var_230 = wp::sub(var_224, var_229);
    // - p_o_2D[1] * s2_2D[0]                                                                 <L 524>
    var_232 = wp::extract(var_123, var_231);
    var_234 = wp::extract(var_119, var_233);
    var_235 = wp::mul(var_232, var_234);
    var_236 = wp::sub(var_230, var_235);
    // - s3_2D[0] * s2_2D[1]                                                                  <L 525>
    var_238 = wp::extract(var_121, var_237);
    var_240 = wp::extract(var_119, var_239);
    var_241 = wp::mul(var_238, var_240);
    var_242 = wp::sub(var_236, var_241);
    // C32 = (                                                                                <L 529>
    // p_o_2D[0] * s3_2D[1]                                                                   <L 530>
    var_244 = wp::extract(var_123, var_243);
    var_246 = wp::extract(var_121, var_245);
    var_247 = wp::mul(var_244, var_246);
    // + p_o_2D[1] * s1_2D[0]                                                                 <L 531>
    var_249 = wp::extract(var_123, var_248);
    var_251 = wp::extract(var_117, var_250);
    var_252 = wp::mul(var_249, var_251);
    var_253 = wp::add(var_247, var_252);
    // + s3_2D[0] * s1_2D[1]                                                                  <L 532>
    var_255 = wp::extract(var_121, var_254);
    var_257 = wp::extract(var_117, var_256);
    var_258 = wp::mul(var_255, var_257);
    var_259 = wp::add(var_253, var_258);
    // - p_o_2D[0] * s1_2D[1]                                                                 <L 533>
    var_261 = wp::extract(var_123, var_260);
    var_263 = wp::extract(var_117, var_262);
    var_264 = wp::mul(var_261, var_263);
    var_265 = wp::sub(var_259, var_264);
    // - p_o_2D[1] * s3_2D[0]                                                                 <L 534>
    var_267 = wp::extract(var_123, var_266);
    var_269 = wp::extract(var_121, var_268);
    var_270 = wp::mul(var_267, var_269);
    var_271 = wp::sub(var_265, var_270);
    // - s1_2D[0] * s3_2D[1]                                                                  <L 535>
    var_273 = wp::extract(var_117, var_272);
    var_275 = wp::extract(var_121, var_274);
    var_276 = wp::mul(var_273, var_275);
    var_277 = wp::sub(var_271, var_276);
    // C33 = (                                                                                <L 539>
    // p_o_2D[0] * s1_2D[1]                                                                   <L 540>
    var_279 = wp::extract(var_123, var_278);
    var_281 = wp::extract(var_117, var_280);
    var_282 = wp::mul(var_279, var_281);
    // + p_o_2D[1] * s2_2D[0]                                                                 <L 541>
    var_284 = wp::extract(var_123, var_283);
    var_286 = wp::extract(var_119, var_285);
    var_287 = wp::mul(var_284, var_286);
    var_288 = wp::add(var_282, var_287);
    // + s1_2D[0] * s2_2D[1]                                                                  <L 542>
    var_290 = wp::extract(var_117, var_289);
    var_292 = wp::extract(var_119, var_291);
    var_293 = wp::mul(var_290, var_292);
    var_294 = wp::add(var_288, var_293);
    // - p_o_2D[0] * s2_2D[1]                                                                 <L 543>
    var_296 = wp::extract(var_123, var_295);
    var_298 = wp::extract(var_119, var_297);
    var_299 = wp::mul(var_296, var_298);
    var_300 = wp::sub(var_294, var_299);
    // - p_o_2D[1] * s1_2D[0]                                                                 <L 544>
    var_302 = wp::extract(var_123, var_301);
    var_304 = wp::extract(var_117, var_303);
    var_305 = wp::mul(var_302, var_304);
    var_306 = wp::sub(var_300, var_305);
    // - s2_2D[0] * s1_2D[1]                                                                  <L 545>
    var_308 = wp::extract(var_119, var_307);
    var_310 = wp::extract(var_117, var_309);
    var_311 = wp::mul(var_308, var_310);
    var_312 = wp::sub(var_306, var_311);
    // comp1 = _same_sign(M_max, C31)                                                         <L 548>
    var_313 = _same_sign_0(var_207, var_242);
    // comp2 = _same_sign(M_max, C32)                                                         <L 549>
    var_314 = _same_sign_0(var_207, var_277);
    // comp3 = _same_sign(M_max, C33)                                                         <L 550>
    var_315 = _same_sign_0(var_207, var_312);
    // if comp1 and comp2 and comp3:                                                          <L 553>
    var_316 = var_313;
    if (var_316) {
        var_316 = var_316 && var_314;
    }
    if (var_316) {
        var_316 = var_316 && var_315;
    }
    if (var_316) {
        // return wp.vec3(C31 / M_max, C32 / M_max, C33 / M_max)                              <L 554>
        var_317 = wp::div(var_242, var_207);
        var_318 = wp::div(var_277, var_207);
        var_319 = wp::div(var_312, var_207);
        var_320 = wp::vec_t<3, wp::float32>(var_317, var_318, var_319);
        return var_320;
    }
    // dmin = FLOAT_MAX                                                                       <L 557>
    var_322 = wp::copy(var_321);
    // lmbda = wp.vec3(0.0, 0.0, 0.0)                                                         <L 558>
    var_326 = wp::vec_t<3, wp::float32>(var_323, var_324, var_325);
    // if not comp1:                                                                          <L 560>
    var_327 = wp::unot(var_313);
    if (var_327) {
        // sublmbda = _S1D(s2, s3)                                                            <L 561>
        var_328 = _S1D_0(var_s2, var_s3);
        // x = sublmbda[0] * s2 + sublmbda[1] * s3                                            <L 562>
        var_330 = wp::extract(var_328, var_329);
        var_331 = wp::mul(var_330, var_s2);
        var_333 = wp::extract(var_328, var_332);
        var_334 = wp::mul(var_333, var_s3);
        var_335 = wp::add(var_331, var_334);
        // d = wp.dot(x, x)                                                                   <L 563>
        var_336 = wp::dot(var_335, var_335);
        // lmbda[0] = 0.0                                                                     <L 564>
        wp::assign_inplace(var_326, var_338, var_337);
        // lmbda[1] = sublmbda[0]                                                             <L 565>
        var_340 = wp::extract(var_328, var_339);
        wp::assign_inplace(var_326, var_341, var_340);
        // lmbda[2] = sublmbda[1]                                                             <L 566>
        var_343 = wp::extract(var_328, var_342);
        wp::assign_inplace(var_326, var_344, var_343);
        // dmin = d                                                                           <L 567>
        var_345 = wp::copy(var_336);
    }
    var_346 = wp::where(var_327, var_345, var_322);
    // if not comp2:                                                                          <L 569>
    var_347 = wp::unot(var_314);
    if (var_347) {
        // sublmbda = _S1D(s1, s3)                                                            <L 570>
        var_348 = _S1D_0(var_s1, var_s3);
        // x = sublmbda[0] * s1 + sublmbda[1] * s3                                            <L 571>
        var_350 = wp::extract(var_348, var_349);
        var_351 = wp::mul(var_350, var_s1);
        var_353 = wp::extract(var_348, var_352);
        var_354 = wp::mul(var_353, var_s3);
        var_355 = wp::add(var_351, var_354);
        // d = wp.dot(x, x)                                                                   <L 572>
        var_356 = wp::dot(var_355, var_355);
        // if d < dmin:                                                                       <L 573>
        var_357 = (var_356 < var_346);
        if (var_357) {
            // lmbda[0] = sublmbda[0]                                                         <L 574>
            var_359 = wp::extract(var_348, var_358);
            wp::assign_inplace(var_326, var_360, var_359);
            // lmbda[1] = 0.0                                                                 <L 575>
            wp::assign_inplace(var_326, var_362, var_361);
            // lmbda[2] = sublmbda[1]                                                         <L 576>
            var_364 = wp::extract(var_348, var_363);
            wp::assign_inplace(var_326, var_365, var_364);
            // dmin = d                                                                       <L 577>
            var_366 = wp::copy(var_356);
        }
        var_367 = wp::where(var_357, var_366, var_346);
    }
    var_368 = wp::where(var_347, var_367, var_346);
    var_369 = wp::where(var_347, var_348, var_328);
    var_370 = wp::where(var_347, var_355, var_335);
    var_371 = wp::where(var_347, var_356, var_336);
    // if not comp3:                                                                          <L 579>
    var_372 = wp::unot(var_315);
    if (var_372) {
        // sublmbda = _S1D(s1, s2)                                                            <L 580>
        var_373 = _S1D_0(var_s1, var_s2);
        // x = sublmbda[0] * s1 + sublmbda[1] * s2                                            <L 581>
        var_375 = wp::extract(var_373, var_374);
        var_376 = wp::mul(var_375, var_s1);
        var_378 = wp::extract(var_373, var_377);
        var_379 = wp::mul(var_378, var_s2);
        var_380 = wp::add(var_376, var_379);
        // d = wp.dot(x, x)                                                                   <L 582>
        var_381 = wp::dot(var_380, var_380);
        // if d < dmin:                                                                       <L 583>
        var_382 = (var_381 < var_368);
        if (var_382) {
            // lmbda[0] = sublmbda[0]                                                         <L 584>
            var_384 = wp::extract(var_373, var_383);
            wp::assign_inplace(var_326, var_385, var_384);
            // lmbda[1] = sublmbda[1]                                                         <L 585>
            var_387 = wp::extract(var_373, var_386);
            wp::assign_inplace(var_326, var_388, var_387);
            // lmbda[2] = 0.0                                                                 <L 586>
            wp::assign_inplace(var_326, var_390, var_389);
        }
    }
    var_391 = wp::where(var_372, var_373, var_369);
    var_392 = wp::where(var_372, var_380, var_370);
    var_393 = wp::where(var_372, var_381, var_371);
    // return lmbda                                                                           <L 587>
    return var_326;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:369
static wp::vec_t<4, wp::float32> _S3D_0(
    wp::vec_t<3, wp::float32> var_s1,
    wp::vec_t<3, wp::float32> var_s2,
    wp::vec_t<3, wp::float32> var_s3,
    wp::vec_t<3, wp::float32> var_s4)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::int32 var_11;
    wp::int32 var_12;
    bool var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    wp::vec_t<4, wp::float32> var_18;
    const wp::float32 var_19 = 0.0;
    const wp::float32 var_20 = 0.0;
    const wp::float32 var_21 = 0.0;
    const wp::float32 var_22 = 0.0;
    wp::vec_t<4, wp::float32> var_23;
    const wp::float32 var_24 = 1e+30;
    wp::float32 var_25;
    bool var_26;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 0;
    wp::float32 var_29;
    wp::vec_t<3, wp::float32> var_30;
    const wp::int32 var_31 = 1;
    wp::float32 var_32;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<3, wp::float32> var_34;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    wp::vec_t<3, wp::float32> var_37;
    wp::vec_t<3, wp::float32> var_38;
    wp::float32 var_39;
    const wp::float32 var_40 = 0.0;
    const wp::int32 var_41 = 0;
    const wp::int32 var_42 = 0;
    wp::float32 var_43;
    const wp::int32 var_44 = 1;
    const wp::int32 var_45 = 1;
    wp::float32 var_46;
    const wp::int32 var_47 = 2;
    const wp::int32 var_48 = 2;
    wp::float32 var_49;
    const wp::int32 var_50 = 3;
    wp::float32 var_51;
    wp::float32 var_52;
    bool var_53;
    wp::vec_t<3, wp::float32> var_54;
    const wp::int32 var_55 = 0;
    wp::float32 var_56;
    wp::vec_t<3, wp::float32> var_57;
    const wp::int32 var_58 = 1;
    wp::float32 var_59;
    wp::vec_t<3, wp::float32> var_60;
    wp::vec_t<3, wp::float32> var_61;
    const wp::int32 var_62 = 2;
    wp::float32 var_63;
    wp::vec_t<3, wp::float32> var_64;
    wp::vec_t<3, wp::float32> var_65;
    wp::float32 var_66;
    bool var_67;
    const wp::int32 var_68 = 0;
    wp::float32 var_69;
    const wp::int32 var_70 = 0;
    const wp::float32 var_71 = 0.0;
    const wp::int32 var_72 = 1;
    const wp::int32 var_73 = 1;
    wp::float32 var_74;
    const wp::int32 var_75 = 2;
    const wp::int32 var_76 = 2;
    wp::float32 var_77;
    const wp::int32 var_78 = 3;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::vec_t<3, wp::float32> var_82;
    wp::vec_t<3, wp::float32> var_83;
    wp::float32 var_84;
    bool var_85;
    wp::vec_t<3, wp::float32> var_86;
    const wp::int32 var_87 = 0;
    wp::float32 var_88;
    wp::vec_t<3, wp::float32> var_89;
    const wp::int32 var_90 = 1;
    wp::float32 var_91;
    wp::vec_t<3, wp::float32> var_92;
    wp::vec_t<3, wp::float32> var_93;
    const wp::int32 var_94 = 2;
    wp::float32 var_95;
    wp::vec_t<3, wp::float32> var_96;
    wp::vec_t<3, wp::float32> var_97;
    wp::float32 var_98;
    bool var_99;
    const wp::int32 var_100 = 0;
    wp::float32 var_101;
    const wp::int32 var_102 = 0;
    const wp::int32 var_103 = 1;
    wp::float32 var_104;
    const wp::int32 var_105 = 1;
    const wp::float32 var_106 = 0.0;
    const wp::int32 var_107 = 2;
    const wp::int32 var_108 = 2;
    wp::float32 var_109;
    const wp::int32 var_110 = 3;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::vec_t<3, wp::float32> var_114;
    wp::vec_t<3, wp::float32> var_115;
    wp::float32 var_116;
    bool var_117;
    wp::vec_t<3, wp::float32> var_118;
    const wp::int32 var_119 = 0;
    wp::float32 var_120;
    wp::vec_t<3, wp::float32> var_121;
    const wp::int32 var_122 = 1;
    wp::float32 var_123;
    wp::vec_t<3, wp::float32> var_124;
    wp::vec_t<3, wp::float32> var_125;
    const wp::int32 var_126 = 2;
    wp::float32 var_127;
    wp::vec_t<3, wp::float32> var_128;
    wp::vec_t<3, wp::float32> var_129;
    wp::float32 var_130;
    bool var_131;
    const wp::int32 var_132 = 0;
    wp::float32 var_133;
    const wp::int32 var_134 = 0;
    const wp::int32 var_135 = 1;
    wp::float32 var_136;
    const wp::int32 var_137 = 1;
    const wp::int32 var_138 = 2;
    wp::float32 var_139;
    const wp::int32 var_140 = 2;
    const wp::float32 var_141 = 0.0;
    const wp::int32 var_142 = 3;
    wp::vec_t<3, wp::float32> var_143;
    wp::vec_t<3, wp::float32> var_144;
    wp::float32 var_145;
    //---------
    // forward
    // def _S3D(s1: wp.vec3, s2: wp.vec3, s3: wp.vec3, s4: wp.vec3) -> wp.vec4:               <L 370>
    // C41 = -_det3(s2, s3, s4)                                                               <L 379>
    var_0 = _det3_0(var_s2, var_s3, var_s4);
    var_1 = wp::neg(var_0);
    // C42 = _det3(s1, s3, s4)                                                                <L 380>
    var_2 = _det3_0(var_s1, var_s3, var_s4);
    // C43 = -_det3(s1, s2, s4)                                                               <L 381>
    var_3 = _det3_0(var_s1, var_s2, var_s4);
    var_4 = wp::neg(var_3);
    // C44 = _det3(s1, s2, s3)                                                                <L 382>
    var_5 = _det3_0(var_s1, var_s2, var_s3);
    // m_det = C41 + C42 + C43 + C44                                                          <L 386>
    var_6 = wp::add(var_1, var_2);
    var_7 = wp::add(var_6, var_4);
    var_8 = wp::add(var_7, var_5);
    // comp1 = _same_sign(m_det, C41)                                                         <L 388>
    var_9 = _same_sign_0(var_8, var_1);
    // comp2 = _same_sign(m_det, C42)                                                         <L 389>
    var_10 = _same_sign_0(var_8, var_2);
    // comp3 = _same_sign(m_det, C43)                                                         <L 390>
    var_11 = _same_sign_0(var_8, var_4);
    // comp4 = _same_sign(m_det, C44)                                                         <L 391>
    var_12 = _same_sign_0(var_8, var_5);
    // if comp1 and comp2 and comp3 and comp4:                                                <L 394>
    var_13 = var_9;
    if (var_13) {
        var_13 = var_13 && var_10;
    }
    if (var_13) {
        var_13 = var_13 && var_11;
    }
    if (var_13) {
        var_13 = var_13 && var_12;
    }
    if (var_13) {
        // return wp.vec4(C41 / m_det, C42 / m_det, C43 / m_det, C44 / m_det)                 <L 395>
        var_14 = wp::div(var_1, var_8);
        var_15 = wp::div(var_2, var_8);
        var_16 = wp::div(var_4, var_8);
        var_17 = wp::div(var_5, var_8);
        var_18 = wp::vec_t<4, wp::float32>(var_14, var_15, var_16, var_17);
        return var_18;
    }
    // lmbda = wp.vec4(0.0, 0.0, 0.0, 0.0)                                                    <L 398>
    var_23 = wp::vec_t<4, wp::float32>(var_19, var_20, var_21, var_22);
    // dmin = FLOAT_MAX                                                                       <L 399>
    var_25 = wp::copy(var_24);
    // if not comp1:                                                                          <L 401>
    var_26 = wp::unot(var_9);
    if (var_26) {
        // sublmbda = _S2D(s2, s3, s4)                                                        <L 402>
        var_27 = _S2D_0(var_s2, var_s3, var_s4);
        // x = sublmbda[0] * s2 + sublmbda[1] * s3 + sublmbda[2] * s4                         <L 403>
        var_29 = wp::extract(var_27, var_28);
        var_30 = wp::mul(var_29, var_s2);
        var_32 = wp::extract(var_27, var_31);
        var_33 = wp::mul(var_32, var_s3);
        var_34 = wp::add(var_30, var_33);
        var_36 = wp::extract(var_27, var_35);
        var_37 = wp::mul(var_36, var_s4);
        var_38 = wp::add(var_34, var_37);
        // d = wp.dot(x, x)                                                                   <L 404>
        var_39 = wp::dot(var_38, var_38);
        // lmbda[0] = 0.0                                                                     <L 405>
        wp::assign_inplace(var_23, var_41, var_40);
        // lmbda[1] = sublmbda[0]                                                             <L 406>
        var_43 = wp::extract(var_27, var_42);
        wp::assign_inplace(var_23, var_44, var_43);
        // lmbda[2] = sublmbda[1]                                                             <L 407>
        var_46 = wp::extract(var_27, var_45);
        wp::assign_inplace(var_23, var_47, var_46);
        // lmbda[3] = sublmbda[2]                                                             <L 408>
        var_49 = wp::extract(var_27, var_48);
        wp::assign_inplace(var_23, var_50, var_49);
        // dmin = d                                                                           <L 409>
        var_51 = wp::copy(var_39);
    }
    var_52 = wp::where(var_26, var_51, var_25);
    // if not comp2:                                                                          <L 411>
    var_53 = wp::unot(var_10);
    if (var_53) {
        // sublmbda = _S2D(s1, s3, s4)                                                        <L 412>
        var_54 = _S2D_0(var_s1, var_s3, var_s4);
        // x = sublmbda[0] * s1 + sublmbda[1] * s3 + sublmbda[2] * s4                         <L 413>
        var_56 = wp::extract(var_54, var_55);
        var_57 = wp::mul(var_56, var_s1);
        var_59 = wp::extract(var_54, var_58);
        var_60 = wp::mul(var_59, var_s3);
        var_61 = wp::add(var_57, var_60);
        var_63 = wp::extract(var_54, var_62);
        var_64 = wp::mul(var_63, var_s4);
        var_65 = wp::add(var_61, var_64);
        // d = wp.dot(x, x)                                                                   <L 414>
        var_66 = wp::dot(var_65, var_65);
        // if d < dmin:                                                                       <L 415>
        var_67 = (var_66 < var_52);
        if (var_67) {
            // lmbda[0] = sublmbda[0]                                                         <L 416>
            var_69 = wp::extract(var_54, var_68);
            wp::assign_inplace(var_23, var_70, var_69);
            // lmbda[1] = 0.0                                                                 <L 417>
            wp::assign_inplace(var_23, var_72, var_71);
            // lmbda[2] = sublmbda[1]                                                         <L 418>
            var_74 = wp::extract(var_54, var_73);
            wp::assign_inplace(var_23, var_75, var_74);
            // lmbda[3] = sublmbda[2]                                                         <L 419>
            var_77 = wp::extract(var_54, var_76);
            wp::assign_inplace(var_23, var_78, var_77);
            // dmin = d                                                                       <L 420>
            var_79 = wp::copy(var_66);
        }
        var_80 = wp::where(var_67, var_79, var_52);
    }
    var_81 = wp::where(var_53, var_80, var_52);
    var_82 = wp::where(var_53, var_54, var_27);
    var_83 = wp::where(var_53, var_65, var_38);
    var_84 = wp::where(var_53, var_66, var_39);
    // if not comp3:                                                                          <L 422>
    var_85 = wp::unot(var_11);
    if (var_85) {
        // sublmbda = _S2D(s1, s2, s4)                                                        <L 423>
        var_86 = _S2D_0(var_s1, var_s2, var_s4);
        // x = sublmbda[0] * s1 + sublmbda[1] * s2 + sublmbda[2] * s4                         <L 424>
        var_88 = wp::extract(var_86, var_87);
        var_89 = wp::mul(var_88, var_s1);
        var_91 = wp::extract(var_86, var_90);
        var_92 = wp::mul(var_91, var_s2);
        var_93 = wp::add(var_89, var_92);
        var_95 = wp::extract(var_86, var_94);
        var_96 = wp::mul(var_95, var_s4);
        var_97 = wp::add(var_93, var_96);
        // d = wp.dot(x, x)                                                                   <L 425>
        var_98 = wp::dot(var_97, var_97);
        // if d < dmin:                                                                       <L 426>
        var_99 = (var_98 < var_81);
        if (var_99) {
            // lmbda[0] = sublmbda[0]                                                         <L 427>
            var_101 = wp::extract(var_86, var_100);
            wp::assign_inplace(var_23, var_102, var_101);
            // lmbda[1] = sublmbda[1]                                                         <L 428>
            var_104 = wp::extract(var_86, var_103);
            wp::assign_inplace(var_23, var_105, var_104);
            // lmbda[2] = 0.0                                                                 <L 429>
            wp::assign_inplace(var_23, var_107, var_106);
            // lmbda[3] = sublmbda[2]                                                         <L 430>
            var_109 = wp::extract(var_86, var_108);
            wp::assign_inplace(var_23, var_110, var_109);
            // dmin = d                                                                       <L 431>
            var_111 = wp::copy(var_98);
        }
        var_112 = wp::where(var_99, var_111, var_81);
    }
    var_113 = wp::where(var_85, var_112, var_81);
    var_114 = wp::where(var_85, var_86, var_82);
    var_115 = wp::where(var_85, var_97, var_83);
    var_116 = wp::where(var_85, var_98, var_84);
    // if not comp4:                                                                          <L 433>
    var_117 = wp::unot(var_12);
    if (var_117) {
        // sublmbda = _S2D(s1, s2, s3)                                                        <L 434>
        var_118 = _S2D_0(var_s1, var_s2, var_s3);
        // x = sublmbda[0] * s1 + sublmbda[1] * s2 + sublmbda[2] * s3                         <L 435>
        var_120 = wp::extract(var_118, var_119);
        var_121 = wp::mul(var_120, var_s1);
        var_123 = wp::extract(var_118, var_122);
        var_124 = wp::mul(var_123, var_s2);
        var_125 = wp::add(var_121, var_124);
        var_127 = wp::extract(var_118, var_126);
        var_128 = wp::mul(var_127, var_s3);
        var_129 = wp::add(var_125, var_128);
        // d = wp.dot(x, x)                                                                   <L 436>
        var_130 = wp::dot(var_129, var_129);
        // if d < dmin:                                                                       <L 437>
        var_131 = (var_130 < var_113);
        if (var_131) {
            // lmbda[0] = sublmbda[0]                                                         <L 438>
            var_133 = wp::extract(var_118, var_132);
            wp::assign_inplace(var_23, var_134, var_133);
            // lmbda[1] = sublmbda[1]                                                         <L 439>
            var_136 = wp::extract(var_118, var_135);
            wp::assign_inplace(var_23, var_137, var_136);
            // lmbda[2] = sublmbda[2]                                                         <L 440>
            var_139 = wp::extract(var_118, var_138);
            wp::assign_inplace(var_23, var_140, var_139);
            // lmbda[3] = 0.0                                                                 <L 441>
            wp::assign_inplace(var_23, var_142, var_141);
        }
    }
    var_143 = wp::where(var_117, var_118, var_114);
    var_144 = wp::where(var_117, var_129, var_115);
    var_145 = wp::where(var_117, var_130, var_116);
    // return lmbda                                                                           <L 442>
    return var_23;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:303
static wp::vec_t<4, wp::float32> _subdistance_0(
    wp::int32 var_n,
    wp::mat_t<4, 3, wp::float32> var_simplex)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 4;
    bool var_1;
    const wp::int32 var_2 = 0;
    wp::vec_t<3, wp::float32> var_3;
    const wp::int32 var_4 = 1;
    wp::vec_t<3, wp::float32> var_5;
    const wp::int32 var_6 = 2;
    wp::vec_t<3, wp::float32> var_7;
    const wp::int32 var_8 = 3;
    wp::vec_t<3, wp::float32> var_9;
    wp::vec_t<4, wp::float32> var_10;
    const wp::int32 var_11 = 3;
    bool var_12;
    const wp::int32 var_13 = 0;
    wp::vec_t<3, wp::float32> var_14;
    const wp::int32 var_15 = 1;
    wp::vec_t<3, wp::float32> var_16;
    const wp::int32 var_17 = 2;
    wp::vec_t<3, wp::float32> var_18;
    wp::vec_t<3, wp::float32> var_19;
    const wp::int32 var_20 = 0;
    wp::float32 var_21;
    const wp::int32 var_22 = 1;
    wp::float32 var_23;
    const wp::int32 var_24 = 2;
    wp::float32 var_25;
    const wp::float32 var_26 = 0.0;
    wp::vec_t<4, wp::float32> var_27;
    const wp::int32 var_28 = 2;
    bool var_29;
    const wp::int32 var_30 = 0;
    wp::vec_t<3, wp::float32> var_31;
    const wp::int32 var_32 = 1;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<2, wp::float32> var_34;
    const wp::int32 var_35 = 0;
    wp::float32 var_36;
    const wp::int32 var_37 = 1;
    wp::float32 var_38;
    const wp::float32 var_39 = 0.0;
    const wp::float32 var_40 = 0.0;
    wp::vec_t<4, wp::float32> var_41;
    const wp::float32 var_42 = 1.0;
    const wp::float32 var_43 = 0.0;
    const wp::float32 var_44 = 0.0;
    const wp::float32 var_45 = 0.0;
    wp::vec_t<4, wp::float32> var_46;
    //---------
    // forward
    // def _subdistance(n: int, simplex: mat43) -> wp.vec4:                                   <L 304>
    // if n == 4:                                                                             <L 305>
    var_1 = (var_n == var_0);
    if (var_1) {
        // return _S3D(simplex[0], simplex[1], simplex[2], simplex[3])                        <L 306>
        var_3 = wp::extract(var_simplex, var_2);
        var_5 = wp::extract(var_simplex, var_4);
        var_7 = wp::extract(var_simplex, var_6);
        var_9 = wp::extract(var_simplex, var_8);
        var_10 = _S3D_0(var_3, var_5, var_7, var_9);
        return var_10;
    }
    // if n == 3:                                                                             <L 307>
    var_12 = (var_n == var_11);
    if (var_12) {
        // lmbda3 = _S2D(simplex[0], simplex[1], simplex[2])                                  <L 308>
        var_14 = wp::extract(var_simplex, var_13);
        var_16 = wp::extract(var_simplex, var_15);
        var_18 = wp::extract(var_simplex, var_17);
        var_19 = _S2D_0(var_14, var_16, var_18);
        // return wp.vec4(lmbda3[0], lmbda3[1], lmbda3[2], 0.0)                               <L 309>
        var_21 = wp::extract(var_19, var_20);
        var_23 = wp::extract(var_19, var_22);
        var_25 = wp::extract(var_19, var_24);
        var_27 = wp::vec_t<4, wp::float32>(var_21, var_23, var_25, var_26);
        return var_27;
    }
    // if n == 2:                                                                             <L 310>
    var_29 = (var_n == var_28);
    if (var_29) {
        // lmbda2 = _S1D(simplex[0], simplex[1])                                              <L 311>
        var_31 = wp::extract(var_simplex, var_30);
        var_33 = wp::extract(var_simplex, var_32);
        var_34 = _S1D_0(var_31, var_33);
        // return wp.vec4(lmbda2[0], lmbda2[1], 0.0, 0.0)                                     <L 312>
        var_36 = wp::extract(var_34, var_35);
        var_38 = wp::extract(var_34, var_37);
        var_41 = wp::vec_t<4, wp::float32>(var_36, var_38, var_39, var_40);
        return var_41;
    }
    // return wp.vec4(1.0, 0.0, 0.0, 0.0)                                                     <L 313>
    var_46 = wp::vec_t<4, wp::float32>(var_42, var_43, var_44, var_45);
    return var_46;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:292
static wp::vec_t<3, wp::float32> _linear_combine_0(
    wp::int32 var_n,
    wp::vec_t<4, wp::float32> var_scl,
    wp::mat_t<4, 3, wp::float32> var_mat)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    bool var_1;
    const wp::int32 var_2 = 0;
    wp::float32 var_3;
    const wp::int32 var_4 = 0;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<3, wp::float32> var_6;
    const wp::int32 var_7 = 2;
    bool var_8;
    const wp::int32 var_9 = 0;
    wp::float32 var_10;
    const wp::int32 var_11 = 0;
    wp::vec_t<3, wp::float32> var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 1;
    wp::float32 var_15;
    const wp::int32 var_16 = 1;
    wp::vec_t<3, wp::float32> var_17;
    wp::vec_t<3, wp::float32> var_18;
    wp::vec_t<3, wp::float32> var_19;
    const wp::int32 var_20 = 3;
    bool var_21;
    const wp::int32 var_22 = 0;
    wp::float32 var_23;
    const wp::int32 var_24 = 0;
    wp::vec_t<3, wp::float32> var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 1;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    wp::vec_t<3, wp::float32> var_30;
    wp::vec_t<3, wp::float32> var_31;
    wp::vec_t<3, wp::float32> var_32;
    const wp::int32 var_33 = 2;
    wp::float32 var_34;
    const wp::int32 var_35 = 2;
    wp::vec_t<3, wp::float32> var_36;
    wp::vec_t<3, wp::float32> var_37;
    wp::vec_t<3, wp::float32> var_38;
    const wp::int32 var_39 = 0;
    wp::float32 var_40;
    const wp::int32 var_41 = 0;
    wp::vec_t<3, wp::float32> var_42;
    wp::vec_t<3, wp::float32> var_43;
    const wp::int32 var_44 = 1;
    wp::float32 var_45;
    const wp::int32 var_46 = 1;
    wp::vec_t<3, wp::float32> var_47;
    wp::vec_t<3, wp::float32> var_48;
    wp::vec_t<3, wp::float32> var_49;
    const wp::int32 var_50 = 2;
    wp::float32 var_51;
    const wp::int32 var_52 = 2;
    wp::vec_t<3, wp::float32> var_53;
    wp::vec_t<3, wp::float32> var_54;
    wp::vec_t<3, wp::float32> var_55;
    const wp::int32 var_56 = 3;
    wp::float32 var_57;
    const wp::int32 var_58 = 3;
    wp::vec_t<3, wp::float32> var_59;
    wp::vec_t<3, wp::float32> var_60;
    wp::vec_t<3, wp::float32> var_61;
    //---------
    // forward
    // def _linear_combine(n: int, scl: wp.vec4, mat: mat43) -> wp.vec3:                      <L 293>
    // if n == 1:                                                                             <L 294>
    var_1 = (var_n == var_0);
    if (var_1) {
        // return scl[0] * mat[0]                                                             <L 295>
        var_3 = wp::extract(var_scl, var_2);
        var_5 = wp::extract(var_mat, var_4);
        var_6 = wp::mul(var_3, var_5);
        return var_6;
    }
    // if n == 2:                                                                             <L 296>
    var_8 = (var_n == var_7);
    if (var_8) {
        // return scl[0] * mat[0] + scl[1] * mat[1]                                           <L 297>
        var_10 = wp::extract(var_scl, var_9);
        var_12 = wp::extract(var_mat, var_11);
        var_13 = wp::mul(var_10, var_12);
        var_15 = wp::extract(var_scl, var_14);
        var_17 = wp::extract(var_mat, var_16);
        var_18 = wp::mul(var_15, var_17);
        var_19 = wp::add(var_13, var_18);
        return var_19;
    }
    // if n == 3:                                                                             <L 298>
    var_21 = (var_n == var_20);
    if (var_21) {
        // return scl[0] * mat[0] + scl[1] * mat[1] + scl[2] * mat[2]                         <L 299>
        var_23 = wp::extract(var_scl, var_22);
        var_25 = wp::extract(var_mat, var_24);
        var_26 = wp::mul(var_23, var_25);
        var_28 = wp::extract(var_scl, var_27);
        var_30 = wp::extract(var_mat, var_29);
        var_31 = wp::mul(var_28, var_30);
        var_32 = wp::add(var_26, var_31);
        var_34 = wp::extract(var_scl, var_33);
        var_36 = wp::extract(var_mat, var_35);
        var_37 = wp::mul(var_34, var_36);
        var_38 = wp::add(var_32, var_37);
        return var_38;
    }
    // return scl[0] * mat[0] + scl[1] * mat[1] + scl[2] * mat[2] + scl[3] * mat[3]           <L 300>
    var_40 = wp::extract(var_scl, var_39);
    var_42 = wp::extract(var_mat, var_41);
    var_43 = wp::mul(var_40, var_42);
    var_45 = wp::extract(var_scl, var_44);
    var_47 = wp::extract(var_mat, var_46);
    var_48 = wp::mul(var_45, var_47);
    var_49 = wp::add(var_43, var_48);
    var_51 = wp::extract(var_scl, var_50);
    var_53 = wp::extract(var_mat, var_52);
    var_54 = wp::mul(var_51, var_53);
    var_55 = wp::add(var_49, var_54);
    var_57 = wp::extract(var_scl, var_56);
    var_59 = wp::extract(var_mat, var_58);
    var_60 = wp::mul(var_57, var_59);
    var_61 = wp::add(var_55, var_60);
    return var_61;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:661
static GJKResult_8184e255 gjk_0(
    wp::float32 var_tolerance,
    wp::int32 var_gjk_iterations,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::vec_t<3, wp::float32> var_x1_0,
    wp::vec_t<3, wp::float32> var_x2_0,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::float32 var_cutoff,
    bool var_is_discrete)
{
    //---------
    // primal vars
    wp::mat_t<4, 3, wp::float32> var_0;
    wp::mat_t<4, 3, wp::float32> var_1;
    wp::mat_t<4, 3, wp::float32> var_2;
    wp::vec_t<4, wp::int32> var_3;
    wp::vec_t<4, wp::int32> var_4;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    const wp::float32 var_7 = 1.0;
    const wp::float32 var_8 = 0.0;
    const wp::float32 var_9 = 0.0;
    const wp::float32 var_10 = 0.0;
    wp::vec_t<4, wp::float32> var_11;
    const wp::float32 var_12 = 0.0;
    const wp::float32 var_13 = 0.5;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::float32 var_17 = 1e-15;
    wp::float32 var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    const wp::float32 var_22 = 0.0;
    wp::float32 var_23;
    wp::range_t var_24;
    wp::int32 var_25;
    bool var_26;
    bool var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    bool var_30;
    SupportPoint_e82efc60 var_31;
    SupportPoint_e82efc60 var_32;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<3, wp::float32>* var_34;
    wp::vec_t<3, wp::float32> var_35;
    wp::vec_t<3, wp::float32> var_36;
    wp::int32* var_37;
    wp::int32 var_38;
    wp::int32 var_39;
    wp::int32* var_40;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::vec_t<3, wp::float32>* var_43;
    wp::vec_t<3, wp::float32> var_44;
    wp::vec_t<3, wp::float32> var_45;
    wp::int32* var_46;
    wp::int32 var_47;
    wp::int32 var_48;
    wp::int32* var_49;
    wp::int32 var_50;
    wp::int32 var_51;
    wp::vec_t<3, wp::float32> var_52;
    wp::vec_t<3, wp::float32> var_53;
    wp::vec_t<3, wp::float32> var_54;
    wp::vec_t<3, wp::float32> var_55;
    wp::vec_t<3, wp::float32> var_56;
    wp::float32 var_57;
    bool var_58;
    wp::vec_t<3, wp::float32> var_59;
    wp::float32 var_60;
    const wp::float32 var_61 = 0.0;
    bool var_62;
    const wp::float32 var_63 = 0.0;
    bool var_64;
    GJKResult_8184e255 var_65;
    const bool var_66 = true;
    const wp::int32 var_67 = 0;
    const wp::float32 var_68 = 1e+30;
    wp::int32* var_69;
    wp::int32 var_70;
    wp::int32 var_71;
    wp::int32* var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    const wp::float32 var_75 = 1e+30;
    bool var_76;
    bool var_77;
    const wp::float32 var_78 = 0.0;
    bool var_79;
    wp::float32 var_80;
    bool var_81;
    GJKResult_8184e255 var_82;
    const bool var_83 = true;
    const wp::int32 var_84 = 0;
    wp::int32* var_85;
    wp::int32 var_86;
    wp::int32 var_87;
    wp::int32* var_88;
    wp::int32 var_89;
    wp::int32 var_90;
    GJKResult_8184e255 var_91;
    wp::float32 var_92;
    const wp::int32 var_93 = 1;
    wp::int32 var_94;
    wp::vec_t<4, wp::float32> var_95;
    const wp::int32 var_96 = 0;
    wp::int32 var_97;
    const wp::int32 var_98 = 0;
    const bool var_99 = true;
    wp::float32 var_100;
    const wp::float32 var_101 = 0.0;
    bool var_102;
    const bool var_103 = false;
    bool var_104;
    bool var_105;
    wp::vec_t<3, wp::float32> var_106;
    wp::vec_t<3, wp::float32> var_107;
    wp::vec_t<3, wp::float32> var_108;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::float32 var_111;
    const wp::int32 var_112 = 1;
    wp::int32 var_113;
    wp::int32 var_114;
    wp::int32 var_115;
    const wp::int32 var_116 = 1;
    const bool var_117 = true;
    wp::float32 var_118;
    const wp::float32 var_119 = 0.0;
    bool var_120;
    const bool var_121 = false;
    bool var_122;
    bool var_123;
    wp::vec_t<3, wp::float32> var_124;
    wp::vec_t<3, wp::float32> var_125;
    wp::vec_t<3, wp::float32> var_126;
    wp::int32 var_127;
    wp::int32 var_128;
    wp::float32 var_129;
    const wp::int32 var_130 = 1;
    wp::int32 var_131;
    wp::int32 var_132;
    wp::int32 var_133;
    const wp::int32 var_134 = 2;
    const bool var_135 = true;
    wp::float32 var_136;
    const wp::float32 var_137 = 0.0;
    bool var_138;
    const bool var_139 = false;
    bool var_140;
    bool var_141;
    wp::vec_t<3, wp::float32> var_142;
    wp::vec_t<3, wp::float32> var_143;
    wp::vec_t<3, wp::float32> var_144;
    wp::int32 var_145;
    wp::int32 var_146;
    wp::float32 var_147;
    const wp::int32 var_148 = 1;
    wp::int32 var_149;
    wp::int32 var_150;
    wp::int32 var_151;
    const wp::int32 var_152 = 3;
    const bool var_153 = true;
    wp::float32 var_154;
    const wp::float32 var_155 = 0.0;
    bool var_156;
    const bool var_157 = false;
    bool var_158;
    bool var_159;
    wp::vec_t<3, wp::float32> var_160;
    wp::vec_t<3, wp::float32> var_161;
    wp::vec_t<3, wp::float32> var_162;
    wp::int32 var_163;
    wp::int32 var_164;
    wp::float32 var_165;
    const wp::int32 var_166 = 1;
    wp::int32 var_167;
    wp::int32 var_168;
    wp::int32 var_169;
    const wp::int32 var_170 = 1;
    bool var_171;
    wp::int32 var_172;
    wp::vec_t<4, wp::float32> var_173;
    wp::vec_t<3, wp::float32> var_174;
    const wp::int32 var_175 = 0;
    bool var_176;
    const wp::float32 var_177 = 0.0;
    wp::float32 var_178;
    wp::float32 var_179;
    wp::float32 var_180;
    const wp::int32 var_181 = 4;
    bool var_182;
    wp::int32 var_183;
    wp::vec_t<4, wp::float32> var_184;
    wp::vec_t<3, wp::float32> var_185;
    wp::float32 var_186;
    wp::float32 var_187;
    GJKResult_8184e255 var_188;
    const bool var_189 = false;
    const wp::int32 var_190 = 0;
    bool var_191;
    wp::vec_t<3, wp::float32> var_192;
    wp::vec_t<3, wp::float32> var_193;
    const wp::int32 var_194 = 0;
    bool var_195;
    wp::vec_t<3, wp::float32> var_196;
    wp::vec_t<3, wp::float32> var_197;
    const wp::float32 var_198 = 0.0;
    bool var_199;
    wp::vec_t<3, wp::float32> var_200;
    wp::vec_t<3, wp::float32> var_201;
    SupportPoint_e82efc60 var_202;
    SupportPoint_e82efc60 var_203;
    wp::vec_t<3, wp::float32>* var_204;
    wp::vec_t<3, wp::float32>* var_205;
    wp::vec_t<3, wp::float32> var_206;
    wp::vec_t<3, wp::float32> var_207;
    wp::vec_t<3, wp::float32> var_208;
    wp::float32 var_209;
    const wp::float32 var_210 = 0.0;
    bool var_211;
    SupportPoint_e82efc60 var_212;
    SupportPoint_e82efc60 var_213;
    bool var_214;
    const wp::int32 var_215 = 4;
    bool var_216;
    bool* var_217;
    bool var_218;
    bool var_219;
    const wp::float32 var_220 = 0.0;
    wp::float32 var_221;
    wp::int32* var_222;
    wp::int32 var_223;
    wp::int32 var_224;
    wp::int32* var_225;
    wp::int32 var_226;
    wp::int32 var_227;
    //---------
    // forward
    // def gjk(                                                                               <L 662>
    // simplex = mat43()                                                                      <L 676>
    var_0 = wp::mat_t<4, 3, wp::float32>();
    // simplex1 = mat43()                                                                     <L 677>
    var_1 = wp::mat_t<4, 3, wp::float32>();
    // simplex2 = mat43()                                                                     <L 678>
    var_2 = wp::mat_t<4, 3, wp::float32>();
    // simplex_index1 = wp.vec4i()                                                            <L 679>
    var_3 = wp::vec_t<4, wp::int32>();
    // simplex_index2 = wp.vec4i()                                                            <L 680>
    var_4 = wp::vec_t<4, wp::int32>();
    // n = int(0)                                                                             <L 681>
    var_6 = wp::int(var_5);
    // lmbda = wp.vec4(1.0, 0.0, 0.0, 0.0)  # barycentric coordinates                         <L 682>
    var_11 = wp::vec_t<4, wp::float32>(var_7, var_8, var_9, var_10);
    // epsilon = wp.where(is_discrete, 0.0, 0.5 * tolerance * tolerance)                      <L 687>
    var_14 = wp::mul(var_13, var_tolerance);
    var_15 = wp::mul(var_14, var_tolerance);
    var_16 = wp::where(var_is_discrete, var_12, var_15);
    // min_norm = wp.where(is_discrete, MINVAL, tolerance)                                    <L 688>
    var_18 = wp::where(var_is_discrete, var_17, var_tolerance);
    // x_k = x1_0 - x2_0                                                                      <L 691>
    var_19 = wp::sub(var_x1_0, var_x2_0);
    // xnorm = wp.sqrt(wp.dot(x_k, x_k))                                                      <L 692>
    var_20 = wp::dot(var_19, var_19);
    var_21 = wp::sqrt(var_20);
    // xnorm_prev = float(0.0)                                                                <L 693>
    var_23 = wp::float(var_22);
    // for k in range(gjk_iterations):                                                        <L 695>
    var_24 = wp::range(var_gjk_iterations);
    start_for_0:;
        if (iter_cmp(var_24) == 0) goto end_for_0;
        var_25 = wp::iter_next(var_24);
        // if xnorm < min_norm or wp.abs(xnorm_prev - xnorm) < MINVAL:                        <L 696>
        var_27 = (var_21 < var_18);
        var_26 = var_27;
        if (!var_26) {
            var_28 = wp::sub(var_23, var_21);
            var_29 = wp::abs(var_28);
            var_30 = (var_29 < var_17);
            var_26 = var_26 || var_30;
        }
        if (var_26) {
            // break                                                                          <L 697>
            goto end_for_0;
        }
        // sp1, sp2, x_dir = _gjk_support(geom1, geom2, geomtype1, geomtype2, x_k, xnorm, simplex, n, is_discrete)       <L 701>
        _gjk_support_0(var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_19, var_21, var_0, var_6, var_is_discrete, var_31, var_32, var_33);
        // simplex1[n] = sp1.point                                                            <L 702>
        var_34 = &((var_31).point);
        var_36 = wp::load(var_34);
        var_35 = wp::copy(var_36);
        wp::assign_inplace(var_1, var_6, var_35);
        // geom1.index = sp1.cached_index                                                     <L 703>
        var_37 = &((var_31).cached_index);
        var_39 = wp::load(var_37);
        var_38 = wp::copy(var_39);
        var_geom1.index = var_38;
        // simplex_index1[n] = sp1.vertex_index                                               <L 704>
        var_40 = &((var_31).vertex_index);
        var_42 = wp::load(var_40);
        var_41 = wp::copy(var_42);
        wp::assign_inplace(var_3, var_6, var_41);
        // simplex2[n] = sp2.point                                                            <L 706>
        var_43 = &((var_32).point);
        var_45 = wp::load(var_43);
        var_44 = wp::copy(var_45);
        wp::assign_inplace(var_2, var_6, var_44);
        // geom2.index = sp2.cached_index                                                     <L 707>
        var_46 = &((var_32).cached_index);
        var_48 = wp::load(var_46);
        var_47 = wp::copy(var_48);
        var_geom2.index = var_47;
        // simplex_index2[n] = sp2.vertex_index                                               <L 708>
        var_49 = &((var_32).vertex_index);
        var_51 = wp::load(var_49);
        var_50 = wp::copy(var_51);
        wp::assign_inplace(var_4, var_6, var_50);
        // simplex[n] = simplex1[n] - simplex2[n]                                             <L 711>
        var_52 = wp::extract(var_1, var_6);
        var_53 = wp::extract(var_2, var_6);
        var_54 = wp::sub(var_52, var_53);
        wp::assign_inplace(var_0, var_6, var_54);
        // if wp.dot(x_dir, x_dir - simplex[n]) < epsilon:                                    <L 715>
        var_55 = wp::extract(var_0, var_6);
        var_56 = wp::sub(var_33, var_55);
        var_57 = wp::dot(var_33, var_56);
        var_58 = (var_57 < var_16);
        if (var_58) {
            // break                                                                          <L 716>
            goto end_for_0;
        }
        // lower = wp.dot(x_dir, simplex[n])                                                  <L 720>
        var_59 = wp::extract(var_0, var_6);
        var_60 = wp::dot(var_33, var_59);
        // if cutoff == 0.0:                                                                  <L 721>
        var_62 = (var_cutoff == var_61);
        if (var_62) {
            // if lower > 0.0:                                                                <L 722>
            var_64 = (var_60 > var_63);
            if (var_64) {
                // result = GJKResult()                                                       <L 723>
                var_65 = GJKResult_8184e255();
                // result.separated = True                                                    <L 724>
                var_65.separated = var_66;
                // result.dim = 0                                                             <L 725>
                var_65.dim = var_67;
                // result.dist = FLOAT_MAX                                                    <L 726>
                var_65.dist = var_68;
                // result.index1 = geom1.index                                                <L 727>
                var_69 = &((var_geom1).index);
                var_71 = wp::load(var_69);
                var_70 = wp::copy(var_71);
                var_65.index1 = var_70;
                // result.index2 = geom2.index                                                <L 728>
                var_72 = &((var_geom2).index);
                var_74 = wp::load(var_72);
                var_73 = wp::copy(var_74);
                var_65.index2 = var_73;
                // return result                                                              <L 729>
                return var_65;
            }
        }
        else {
            // elif cutoff < FLOAT_MAX:                                                       <L 730>
            var_76 = (var_cutoff < var_75);
            if (var_76) {
                // if lower > 0.0 and lower >= cutoff * xnorm:                                <L 731>
                var_79 = (var_60 > var_78);
                var_77 = var_79;
                if (var_77) {
                    var_80 = wp::mul(var_cutoff, var_21);
                    var_81 = (var_60 >= var_80);
                    var_77 = var_77 && var_81;
                }
                if (var_77) {
                    // result = GJKResult()                                                   <L 732>
                    var_82 = GJKResult_8184e255();
                    // result.separated = True                                                <L 733>
                    var_82.separated = var_83;
                    // result.dim = 0                                                         <L 734>
                    var_82.dim = var_84;
                    // result.dist = FLOAT_MAX                                                <L 735>
                    var_82.dist = var_75;
                    // result.index1 = geom1.index                                            <L 736>
                    var_85 = &((var_geom1).index);
                    var_87 = wp::load(var_85);
                    var_86 = wp::copy(var_87);
                    var_82.index1 = var_86;
                    // result.index2 = geom2.index                                            <L 737>
                    var_88 = &((var_geom2).index);
                    var_90 = wp::load(var_88);
                    var_89 = wp::copy(var_90);
                    var_82.index2 = var_89;
                    // return result                                                          <L 738>
                    return var_82;
                }
            }
        }
        var_91 = wp::where(var_62, var_65, var_82);
        var_92 = wp::where(var_62, var_68, var_75);
        // lmbda = _subdistance(n + 1, simplex)                                               <L 742>
        var_94 = wp::add(var_6, var_93);
        var_95 = _subdistance_0(var_94, var_0);
        // n = int(0)                                                                         <L 745>
        var_97 = wp::int(var_96);
        // for i in range(4):                                                                 <L 746>
        // if lmbda[i] == 0.0:                                                                <L 747>
        var_100 = wp::extract(var_95, var_98);
        var_102 = (var_100 == var_101);
        if (var_102) {
            // continue                                                                       <L 748>
        }
        var_104 = wp::where(var_102, var_103, var_99);
        // simplex[n] = simplex[i]                                                            <L 750>
        var_105 = wp::copy(var_104);
        if (var_105) {
            var_106 = wp::extract(var_0, var_98);
            wp::assign_inplace(var_0, var_97, var_106);
            // simplex1[n] = simplex1[i]                                                      <L 751>
            var_107 = wp::extract(var_1, var_98);
            wp::assign_inplace(var_1, var_97, var_107);
            // simplex2[n] = simplex2[i]                                                      <L 752>
            var_108 = wp::extract(var_2, var_98);
            wp::assign_inplace(var_2, var_97, var_108);
            // simplex_index1[n] = simplex_index1[i]                                          <L 753>
            var_109 = wp::extract(var_3, var_98);
            wp::assign_inplace(var_3, var_97, var_109);
            // simplex_index2[n] = simplex_index2[i]                                          <L 754>
            var_110 = wp::extract(var_4, var_98);
            wp::assign_inplace(var_4, var_97, var_110);
            // lmbda[n] = lmbda[i]                                                            <L 755>
            var_111 = wp::extract(var_95, var_98);
            wp::assign_inplace(var_95, var_97, var_111);
            // n += int(1)                                                                    <L 756>
            var_113 = wp::int(var_112);
            var_114 = wp::add(var_97, var_113);
        }
        var_115 = wp::where(var_105, var_114, var_97);
        // if lmbda[i] == 0.0:                                                                <L 747>
        var_118 = wp::extract(var_95, var_116);
        var_120 = (var_118 == var_119);
        if (var_120) {
            // continue                                                                       <L 748>
        }
        var_122 = wp::where(var_120, var_121, var_117);
        // simplex[n] = simplex[i]                                                            <L 750>
        var_123 = wp::copy(var_122);
        if (var_123) {
            var_124 = wp::extract(var_0, var_116);
            wp::assign_inplace(var_0, var_115, var_124);
            // simplex1[n] = simplex1[i]                                                      <L 751>
            var_125 = wp::extract(var_1, var_116);
            wp::assign_inplace(var_1, var_115, var_125);
            // simplex2[n] = simplex2[i]                                                      <L 752>
            var_126 = wp::extract(var_2, var_116);
            wp::assign_inplace(var_2, var_115, var_126);
            // simplex_index1[n] = simplex_index1[i]                                          <L 753>
            var_127 = wp::extract(var_3, var_116);
            wp::assign_inplace(var_3, var_115, var_127);
            // simplex_index2[n] = simplex_index2[i]                                          <L 754>
            var_128 = wp::extract(var_4, var_116);
            wp::assign_inplace(var_4, var_115, var_128);
            // lmbda[n] = lmbda[i]                                                            <L 755>
            var_129 = wp::extract(var_95, var_116);
            wp::assign_inplace(var_95, var_115, var_129);
            // n += int(1)                                                                    <L 756>
            var_131 = wp::int(var_130);
            var_132 = wp::add(var_115, var_131);
        }
        var_133 = wp::where(var_123, var_132, var_115);
        // if lmbda[i] == 0.0:                                                                <L 747>
        var_136 = wp::extract(var_95, var_134);
        var_138 = (var_136 == var_137);
        if (var_138) {
            // continue                                                                       <L 748>
        }
        var_140 = wp::where(var_138, var_139, var_135);
        // simplex[n] = simplex[i]                                                            <L 750>
        var_141 = wp::copy(var_140);
        if (var_141) {
            var_142 = wp::extract(var_0, var_134);
            wp::assign_inplace(var_0, var_133, var_142);
            // simplex1[n] = simplex1[i]                                                      <L 751>
            var_143 = wp::extract(var_1, var_134);
            wp::assign_inplace(var_1, var_133, var_143);
            // simplex2[n] = simplex2[i]                                                      <L 752>
            var_144 = wp::extract(var_2, var_134);
            wp::assign_inplace(var_2, var_133, var_144);
            // simplex_index1[n] = simplex_index1[i]                                          <L 753>
            var_145 = wp::extract(var_3, var_134);
            wp::assign_inplace(var_3, var_133, var_145);
            // simplex_index2[n] = simplex_index2[i]                                          <L 754>
            var_146 = wp::extract(var_4, var_134);
            wp::assign_inplace(var_4, var_133, var_146);
            // lmbda[n] = lmbda[i]                                                            <L 755>
            var_147 = wp::extract(var_95, var_134);
            wp::assign_inplace(var_95, var_133, var_147);
            // n += int(1)                                                                    <L 756>
            var_149 = wp::int(var_148);
            var_150 = wp::add(var_133, var_149);
        }
        var_151 = wp::where(var_141, var_150, var_133);
        // if lmbda[i] == 0.0:                                                                <L 747>
        var_154 = wp::extract(var_95, var_152);
        var_156 = (var_154 == var_155);
        if (var_156) {
            // continue                                                                       <L 748>
        }
        var_158 = wp::where(var_156, var_157, var_153);
        // simplex[n] = simplex[i]                                                            <L 750>
        var_159 = wp::copy(var_158);
        if (var_159) {
            var_160 = wp::extract(var_0, var_152);
            wp::assign_inplace(var_0, var_151, var_160);
            // simplex1[n] = simplex1[i]                                                      <L 751>
            var_161 = wp::extract(var_1, var_152);
            wp::assign_inplace(var_1, var_151, var_161);
            // simplex2[n] = simplex2[i]                                                      <L 752>
            var_162 = wp::extract(var_2, var_152);
            wp::assign_inplace(var_2, var_151, var_162);
            // simplex_index1[n] = simplex_index1[i]                                          <L 753>
            var_163 = wp::extract(var_3, var_152);
            wp::assign_inplace(var_3, var_151, var_163);
            // simplex_index2[n] = simplex_index2[i]                                          <L 754>
            var_164 = wp::extract(var_4, var_152);
            wp::assign_inplace(var_4, var_151, var_164);
            // lmbda[n] = lmbda[i]                                                            <L 755>
            var_165 = wp::extract(var_95, var_152);
            wp::assign_inplace(var_95, var_151, var_165);
            // n += int(1)                                                                    <L 756>
            var_167 = wp::int(var_166);
            var_168 = wp::add(var_151, var_167);
        }
        var_169 = wp::where(var_159, var_168, var_151);
        // if n < 1:                                                                          <L 759>
        var_171 = (var_169 < var_170);
        if (var_171) {
            // break                                                                          <L 760>
            wp::assign(var_6, var_169);
            wp::assign(var_11, var_95);
            goto end_for_0;
        }
        var_172 = wp::where(var_171, var_6, var_169);
        var_173 = wp::where(var_171, var_11, var_95);
        // x_k = _linear_combine(n, lmbda, simplex)                                           <L 763>
        var_174 = _linear_combine_0(var_172, var_173, var_0);
        // xnorm_prev = wp.where(k == 0, 0.0, xnorm)                                          <L 765>
        var_176 = (var_25 == var_175);
        var_178 = wp::where(var_176, var_177, var_21);
        // xnorm = wp.sqrt(wp.dot(x_k, x_k))                                                  <L 766>
        var_179 = wp::dot(var_174, var_174);
        var_180 = wp::sqrt(var_179);
        // if n == 4:                                                                         <L 769>
        var_182 = (var_172 == var_181);
        if (var_182) {
            // break                                                                          <L 770>
            wp::assign(var_6, var_172);
            wp::assign(var_11, var_173);
            wp::assign(var_19, var_174);
            wp::assign(var_21, var_180);
            wp::assign(var_23, var_178);
            goto end_for_0;
        }
        var_183 = wp::where(var_182, var_6, var_172);
        var_184 = wp::where(var_182, var_11, var_173);
        var_185 = wp::where(var_182, var_19, var_174);
        var_186 = wp::where(var_182, var_21, var_180);
        var_187 = wp::where(var_182, var_23, var_178);
        wp::assign(var_6, var_183);
        wp::assign(var_11, var_184);
        wp::assign(var_19, var_185);
        wp::assign(var_21, var_186);
        wp::assign(var_23, var_187);
        goto start_for_0;
    end_for_0:;
    // result = GJKResult()                                                                   <L 772>
    var_188 = GJKResult_8184e255();
    // result.separated = False                                                               <L 773>
    var_188.separated = var_189;
    // result.x1 = wp.where(n == 0, x1_0, _linear_combine(n, lmbda, simplex1))                <L 778>
    var_191 = (var_6 == var_190);
    var_192 = _linear_combine_0(var_6, var_11, var_1);
    var_193 = wp::where(var_191, var_x1_0, var_192);
    var_188.x1 = var_193;
    // result.x2 = wp.where(n == 0, x2_0, _linear_combine(n, lmbda, simplex2))                <L 779>
    var_195 = (var_6 == var_194);
    var_196 = _linear_combine_0(var_6, var_11, var_2);
    var_197 = wp::where(var_195, var_x2_0, var_196);
    var_188.x2 = var_197;
    // if xnorm > 0.0:                                                                        <L 781>
    var_199 = (var_21 > var_198);
    if (var_199) {
        // dir = x_k / xnorm                                                                  <L 782>
        var_200 = wp::div(var_19, var_21);
        // sp1 = support(geom1, geomtype1, -dir)                                              <L 783>
        var_201 = wp::neg(var_200);
        var_202 = support_0(var_geom1, var_geomtype1, var_201);
        // sp2 = support(geom2, geomtype2, dir)                                               <L 784>
        var_203 = support_0(var_geom2, var_geomtype2, var_200);
        // result.separated = wp.dot(x_k, sp1.point - sp2.point) > 0.0                        <L 785>
        var_204 = &((var_202).point);
        var_205 = &((var_203).point);
        var_207 = wp::load(var_204);
        var_208 = wp::load(var_205);
        var_206 = wp::sub(var_207, var_208);
        var_209 = wp::dot(var_19, var_206);
        var_211 = (var_209 > var_210);
        var_188.separated = var_211;
    }
    var_212 = wp::where(var_199, var_202, var_31);
    var_213 = wp::where(var_199, var_203, var_32);
    // result.dist = wp.where(n == 4 and not result.separated, 0.0, xnorm)                    <L 788>
    var_216 = (var_6 == var_215);
    var_214 = var_216;
    if (var_214) {
        var_217 = &((var_188).separated);
        var_219 = wp::load(var_217);
        var_218 = wp::unot(var_219);
        var_214 = var_214 && var_218;
    }
    var_221 = wp::where(var_214, var_220, var_21);
    var_188.dist = var_221;
    // result.dim = n                                                                         <L 790>
    var_188.dim = var_6;
    // result.simplex1 = simplex1                                                             <L 791>
    var_188.simplex1 = var_1;
    // result.simplex2 = simplex2                                                             <L 792>
    var_188.simplex2 = var_2;
    // result.simplex_index1 = simplex_index1                                                 <L 793>
    var_188.simplex_index1 = var_3;
    // result.simplex_index2 = simplex_index2                                                 <L 794>
    var_188.simplex_index2 = var_4;
    // result.simplex = simplex                                                               <L 795>
    var_188.simplex = var_0;
    // result.index1 = geom1.index                                                            <L 796>
    var_222 = &((var_geom1).index);
    var_224 = wp::load(var_222);
    var_223 = wp::copy(var_224);
    var_188.index1 = var_223;
    // result.index2 = geom2.index                                                            <L 797>
    var_225 = &((var_geom2).index);
    var_227 = wp::load(var_225);
    var_226 = wp::copy(var_227);
    var_188.index2 = var_226;
    // return result                                                                          <L 798>
    return var_188;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:814
static wp::vec_t<3, wp::float32> _tri_affine_coord_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> var_p)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    wp::float32 var_1;
    const wp::int32 var_2 = 2;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 2;
    wp::float32 var_6;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 1;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    const wp::int32 var_19 = 1;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 1;
    wp::float32 var_24;
    const wp::int32 var_25 = 2;
    wp::float32 var_26;
    wp::float32 var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 2;
    wp::float32 var_30;
    const wp::int32 var_31 = 1;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    const wp::int32 var_35 = 0;
    wp::float32 var_36;
    const wp::int32 var_37 = 2;
    wp::float32 var_38;
    wp::float32 var_39;
    const wp::int32 var_40 = 2;
    wp::float32 var_41;
    const wp::int32 var_42 = 0;
    wp::float32 var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    const wp::int32 var_46 = 0;
    wp::float32 var_47;
    const wp::int32 var_48 = 2;
    wp::float32 var_49;
    wp::float32 var_50;
    wp::float32 var_51;
    const wp::int32 var_52 = 2;
    wp::float32 var_53;
    const wp::int32 var_54 = 0;
    wp::float32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    const wp::int32 var_58 = 0;
    wp::float32 var_59;
    const wp::int32 var_60 = 2;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    const wp::int32 var_64 = 2;
    wp::float32 var_65;
    const wp::int32 var_66 = 0;
    wp::float32 var_67;
    wp::float32 var_68;
    wp::float32 var_69;
    const wp::int32 var_70 = 0;
    wp::float32 var_71;
    const wp::int32 var_72 = 1;
    wp::float32 var_73;
    wp::float32 var_74;
    const wp::int32 var_75 = 1;
    wp::float32 var_76;
    const wp::int32 var_77 = 0;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 0;
    wp::float32 var_82;
    const wp::int32 var_83 = 1;
    wp::float32 var_84;
    wp::float32 var_85;
    wp::float32 var_86;
    const wp::int32 var_87 = 1;
    wp::float32 var_88;
    const wp::int32 var_89 = 0;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float32 var_92;
    const wp::int32 var_93 = 0;
    wp::float32 var_94;
    const wp::int32 var_95 = 1;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    const wp::int32 var_99 = 1;
    wp::float32 var_100;
    const wp::int32 var_101 = 0;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::float32 var_104;
    const wp::float32 var_105 = 0.0;
    const wp::int32 var_106 = 0;
    const wp::int32 var_107 = 0;
    wp::float32 var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    bool var_111;
    bool var_112;
    bool var_113;
    wp::float32 var_114;
    const wp::int32 var_115 = 1;
    const wp::int32 var_116 = 2;
    bool var_117;
    wp::float32 var_118;
    const wp::int32 var_119 = 0;
    const wp::int32 var_120 = 2;
    wp::float32 var_121;
    const wp::int32 var_122 = 0;
    const wp::int32 var_123 = 1;
    wp::float32 var_124;
    wp::int32 var_125;
    wp::int32 var_126;
    wp::float32 var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    wp::float32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    wp::float32 var_133;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::float32 var_138;
    wp::float32 var_139;
    wp::float32 var_140;
    wp::float32 var_141;
    wp::float32 var_142;
    wp::float32 var_143;
    wp::float32 var_144;
    wp::float32 var_145;
    wp::float32 var_146;
    wp::float32 var_147;
    wp::float32 var_148;
    wp::float32 var_149;
    wp::float32 var_150;
    wp::float32 var_151;
    wp::float32 var_152;
    wp::float32 var_153;
    wp::float32 var_154;
    wp::float32 var_155;
    wp::float32 var_156;
    wp::float32 var_157;
    wp::float32 var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    wp::float32 var_161;
    wp::float32 var_162;
    wp::float32 var_163;
    wp::float32 var_164;
    wp::float32 var_165;
    wp::float32 var_166;
    wp::float32 var_167;
    wp::float32 var_168;
    wp::float32 var_169;
    wp::float32 var_170;
    wp::float32 var_171;
    wp::float32 var_172;
    wp::float32 var_173;
    wp::float32 var_174;
    wp::float32 var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    wp::float32 var_178;
    wp::float32 var_179;
    wp::float32 var_180;
    wp::float32 var_181;
    wp::float32 var_182;
    wp::float32 var_183;
    wp::float32 var_184;
    wp::float32 var_185;
    wp::float32 var_186;
    wp::float32 var_187;
    wp::float32 var_188;
    wp::float32 var_189;
    wp::float32 var_190;
    wp::float32 var_191;
    wp::float32 var_192;
    wp::float32 var_193;
    wp::float32 var_194;
    wp::float32 var_195;
    wp::float32 var_196;
    wp::float32 var_197;
    wp::float32 var_198;
    wp::float32 var_199;
    wp::float32 var_200;
    wp::float32 var_201;
    wp::vec_t<3, wp::float32> var_202;
    //---------
    // forward
    // def _tri_affine_coord(v1: wp.vec3, v2: wp.vec3, v3: wp.vec3, p: wp.vec3) -> wp.vec3:       <L 815>
    // M_14 = v2[1] * v3[2] - v2[2] * v3[1] - v1[1] * v3[2] + v1[2] * v3[1] + v1[1] * v2[2] - v1[2] * v2[1]       <L 817>
    var_1 = wp::extract(var_v2, var_0);
    var_3 = wp::extract(var_v3, var_2);
    var_4 = wp::mul(var_1, var_3);
    var_6 = wp::extract(var_v2, var_5);
    var_8 = wp::extract(var_v3, var_7);
    var_9 = wp::mul(var_6, var_8);
    var_10 = wp::sub(var_4, var_9);
    var_12 = wp::extract(var_v1, var_11);
    var_14 = wp::extract(var_v3, var_13);
    var_15 = wp::mul(var_12, var_14);
    var_16 = wp::sub(var_10, var_15);
    var_18 = wp::extract(var_v1, var_17);
    var_20 = wp::extract(var_v3, var_19);
    var_21 = wp::mul(var_18, var_20);
    var_22 = wp::add(var_16, var_21);
    var_24 = wp::extract(var_v1, var_23);
    var_26 = wp::extract(var_v2, var_25);
    var_27 = wp::mul(var_24, var_26);
    var_28 = wp::add(var_22, var_27);
    var_30 = wp::extract(var_v1, var_29);
    var_32 = wp::extract(var_v2, var_31);
    var_33 = wp::mul(var_30, var_32);
    var_34 = wp::sub(var_28, var_33);
    // M_24 = v2[0] * v3[2] - v2[2] * v3[0] - v1[0] * v3[2] + v1[2] * v3[0] + v1[0] * v2[2] - v1[2] * v2[0]       <L 818>
    var_36 = wp::extract(var_v2, var_35);
    var_38 = wp::extract(var_v3, var_37);
    var_39 = wp::mul(var_36, var_38);
    var_41 = wp::extract(var_v2, var_40);
    var_43 = wp::extract(var_v3, var_42);
    var_44 = wp::mul(var_41, var_43);
    var_45 = wp::sub(var_39, var_44);
    var_47 = wp::extract(var_v1, var_46);
    var_49 = wp::extract(var_v3, var_48);
    var_50 = wp::mul(var_47, var_49);
    var_51 = wp::sub(var_45, var_50);
    var_53 = wp::extract(var_v1, var_52);
    var_55 = wp::extract(var_v3, var_54);
    var_56 = wp::mul(var_53, var_55);
    var_57 = wp::add(var_51, var_56);
    var_59 = wp::extract(var_v1, var_58);
    var_61 = wp::extract(var_v2, var_60);
    var_62 = wp::mul(var_59, var_61);
    var_63 = wp::add(var_57, var_62);
    var_65 = wp::extract(var_v1, var_64);
    var_67 = wp::extract(var_v2, var_66);
    var_68 = wp::mul(var_65, var_67);
    var_69 = wp::sub(var_63, var_68);
    // M_34 = v2[0] * v3[1] - v2[1] * v3[0] - v1[0] * v3[1] + v1[1] * v3[0] + v1[0] * v2[1] - v1[1] * v2[0]       <L 819>
    var_71 = wp::extract(var_v2, var_70);
    var_73 = wp::extract(var_v3, var_72);
    var_74 = wp::mul(var_71, var_73);
    var_76 = wp::extract(var_v2, var_75);
    var_78 = wp::extract(var_v3, var_77);
    var_79 = wp::mul(var_76, var_78);
    var_80 = wp::sub(var_74, var_79);
    var_82 = wp::extract(var_v1, var_81);
    var_84 = wp::extract(var_v3, var_83);
    var_85 = wp::mul(var_82, var_84);
    var_86 = wp::sub(var_80, var_85);
    var_88 = wp::extract(var_v1, var_87);
    var_90 = wp::extract(var_v3, var_89);
    var_91 = wp::mul(var_88, var_90);
    var_92 = wp::add(var_86, var_91);
    var_94 = wp::extract(var_v1, var_93);
    var_96 = wp::extract(var_v2, var_95);
    var_97 = wp::mul(var_94, var_96);
    var_98 = wp::add(var_92, var_97);
    var_100 = wp::extract(var_v1, var_99);
    var_102 = wp::extract(var_v2, var_101);
    var_103 = wp::mul(var_100, var_102);
    var_104 = wp::sub(var_98, var_103);
    // M_max = 0.0                                                                            <L 823>
    // x = 0                                                                                  <L 824>
    // y = 0                                                                                  <L 825>
    // mu1 = wp.abs(M_14)                                                                     <L 827>
    var_108 = wp::abs(var_34);
    // mu2 = wp.abs(M_24)                                                                     <L 828>
    var_109 = wp::abs(var_69);
    // mu3 = wp.abs(M_34)                                                                     <L 829>
    var_110 = wp::abs(var_104);
    // if mu1 >= mu2 and mu1 >= mu3:                                                          <L 831>
    var_112 = (var_108 >= var_109);
    var_111 = var_112;
    if (var_111) {
        var_113 = (var_108 >= var_110);
        var_111 = var_111 && var_113;
    }
    if (var_111) {
        // M_max = M_14                                                                       <L 832>
        var_114 = wp::copy(var_34);
        // x = 1                                                                              <L 833>
        // y = 2                                                                              <L 834>
    }
    else {
        // elif mu2 >= mu3:                                                                   <L 835>
        var_117 = (var_109 >= var_110);
        if (var_117) {
            // M_max = M_24                                                                   <L 836>
            var_118 = wp::copy(var_69);
            // x = 0                                                                          <L 837>
            // y = 2                                                                          <L 838>
        }
        else {
            // M_max = M_34                                                                   <L 840>
            var_121 = wp::copy(var_104);
            // x = 0                                                                          <L 841>
            // y = 1                                                                          <L 842>
        }
        var_124 = wp::where(var_117, var_118, var_121);
        var_125 = wp::where(var_117, var_119, var_122);
        var_126 = wp::where(var_117, var_120, var_123);
    }
    var_127 = wp::where(var_111, var_114, var_124);
    var_128 = wp::where(var_111, var_115, var_125);
    var_129 = wp::where(var_111, var_116, var_126);
    // C31 = p[x] * v2[y] + p[y] * v3[x] + v2[x] * v3[y] - p[x] * v3[y] - p[y] * v2[x] - v3[x] * v2[y]       <L 845>
    var_130 = wp::extract(var_p, var_128);
    var_131 = wp::extract(var_v2, var_129);
    var_132 = wp::mul(var_130, var_131);
    var_133 = wp::extract(var_p, var_129);
    var_134 = wp::extract(var_v3, var_128);
    var_135 = wp::mul(var_133, var_134);
    var_136 = wp::add(var_132, var_135);
    var_137 = wp::extract(var_v2, var_128);
    var_138 = wp::extract(var_v3, var_129);
    var_139 = wp::mul(var_137, var_138);
    var_140 = wp::add(var_136, var_139);
    var_141 = wp::extract(var_p, var_128);
    var_142 = wp::extract(var_v3, var_129);
    var_143 = wp::mul(var_141, var_142);
    var_144 = wp::sub(var_140, var_143);
    var_145 = wp::extract(var_p, var_129);
    var_146 = wp::extract(var_v2, var_128);
    var_147 = wp::mul(var_145, var_146);
    var_148 = wp::sub(var_144, var_147);
    var_149 = wp::extract(var_v3, var_128);
    var_150 = wp::extract(var_v2, var_129);
    var_151 = wp::mul(var_149, var_150);
    var_152 = wp::sub(var_148, var_151);
    // C32 = p[x] * v3[y] + p[y] * v1[x] + v3[x] * v1[y] - p[x] * v1[y] - p[y] * v3[x] - v1[x] * v3[y]       <L 848>
    var_153 = wp::extract(var_p, var_128);
    var_154 = wp::extract(var_v3, var_129);
    var_155 = wp::mul(var_153, var_154);
    var_156 = wp::extract(var_p, var_129);
    var_157 = wp::extract(var_v1, var_128);
    var_158 = wp::mul(var_156, var_157);
    var_159 = wp::add(var_155, var_158);
    var_160 = wp::extract(var_v3, var_128);
    var_161 = wp::extract(var_v1, var_129);
    var_162 = wp::mul(var_160, var_161);
    var_163 = wp::add(var_159, var_162);
    var_164 = wp::extract(var_p, var_128);
    var_165 = wp::extract(var_v1, var_129);
    var_166 = wp::mul(var_164, var_165);
    var_167 = wp::sub(var_163, var_166);
    var_168 = wp::extract(var_p, var_129);
    var_169 = wp::extract(var_v3, var_128);
    var_170 = wp::mul(var_168, var_169);
    var_171 = wp::sub(var_167, var_170);
    var_172 = wp::extract(var_v1, var_128);
    var_173 = wp::extract(var_v3, var_129);
    var_174 = wp::mul(var_172, var_173);
    var_175 = wp::sub(var_171, var_174);
    // C33 = p[x] * v1[y] + p[y] * v2[x] + v1[x] * v2[y] - p[x] * v2[y] - p[y] * v1[x] - v2[x] * v1[y]       <L 851>
    var_176 = wp::extract(var_p, var_128);
    var_177 = wp::extract(var_v1, var_129);
    var_178 = wp::mul(var_176, var_177);
    var_179 = wp::extract(var_p, var_129);
    var_180 = wp::extract(var_v2, var_128);
    var_181 = wp::mul(var_179, var_180);
    var_182 = wp::add(var_178, var_181);
    var_183 = wp::extract(var_v1, var_128);
    var_184 = wp::extract(var_v2, var_129);
    var_185 = wp::mul(var_183, var_184);
    var_186 = wp::add(var_182, var_185);
    var_187 = wp::extract(var_p, var_128);
    var_188 = wp::extract(var_v2, var_129);
    var_189 = wp::mul(var_187, var_188);
    var_190 = wp::sub(var_186, var_189);
    var_191 = wp::extract(var_p, var_129);
    var_192 = wp::extract(var_v1, var_128);
    var_193 = wp::mul(var_191, var_192);
    var_194 = wp::sub(var_190, var_193);
    var_195 = wp::extract(var_v2, var_128);
    var_196 = wp::extract(var_v1, var_129);
    var_197 = wp::mul(var_195, var_196);
    var_198 = wp::sub(var_194, var_197);
    // return wp.vec3(C31 / M_max, C32 / M_max, C33 / M_max)                                  <L 854>
    var_199 = wp::div(var_152, var_127);
    var_200 = wp::div(var_175, var_127);
    var_201 = wp::div(var_198, var_127);
    var_202 = wp::vec_t<3, wp::float32>(var_199, var_200, var_201);
    return var_202;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/warp/_src/math.py:0
static wp::float32 norm_l2_0(
    wp::vec_t<3, wp::float32> var_v)
{
    //---------
    // primal vars
    wp::float32 var_0;
    //---------
    // forward
    // def norm_l2(v: Any) -> float:                                                          <L 1>
    // return wp.length(v)                                                                    <L 12>
    var_0 = wp::length(var_v);
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2549
static void _inflate_0(
    GJKResult_8184e255 var_result,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::float32 var_margin1,
    wp::float32 var_margin2,
    wp::float32 & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    wp::float32* var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::vec_t<3, wp::float32>* var_3;
    wp::vec_t<3, wp::float32> var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<3, wp::float32>* var_6;
    wp::vec_t<3, wp::float32> var_7;
    wp::vec_t<3, wp::float32> var_8;
    const wp::int32 var_9 = 1;
    bool var_10;
    wp::vec_t<4, wp::int32>* var_11;
    const wp::int32 var_12 = 0;
    wp::int32 var_13;
    wp::vec_t<4, wp::int32> var_14;
    const bool var_15 = false;
    bool var_16;
    wp::int32* var_17;
    wp::range_t var_18;
    wp::int32 var_19;
    wp::int32 var_20;
    wp::vec_t<4, wp::int32>* var_21;
    wp::int32 var_22;
    wp::vec_t<4, wp::int32> var_23;
    bool var_24;
    const bool var_25 = true;
    bool var_26;
    const wp::float32 var_27 = 0.0;
    const wp::float32 var_28 = 0.0;
    const wp::float32 var_29 = 1.0;
    wp::vec_t<3, wp::float32> var_30;
    SupportPoint_e82efc60 var_31;
    wp::vec_t<3, wp::float32>* var_32;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<3, wp::float32> var_34;
    wp::vec_t<3, wp::float32> var_35;
    wp::mat_t<6, 3, wp::float32>* var_36;
    const wp::int32 var_37 = 3;
    wp::vec_t<3, wp::float32> var_38;
    wp::mat_t<6, 3, wp::float32> var_39;
    wp::mat_t<6, 3, wp::float32>* var_40;
    const wp::int32 var_41 = 4;
    wp::vec_t<3, wp::float32> var_42;
    wp::mat_t<6, 3, wp::float32> var_43;
    wp::mat_t<6, 3, wp::float32>* var_44;
    const wp::int32 var_45 = 5;
    wp::vec_t<3, wp::float32> var_46;
    wp::mat_t<6, 3, wp::float32> var_47;
    wp::vec_t<3, wp::float32> var_48;
    bool var_49;
    const wp::int32 var_50 = 0;
    wp::float32 var_51;
    const wp::float32 var_52 = 0.0;
    bool var_53;
    const wp::int32 var_54 = 1;
    wp::float32 var_55;
    const wp::float32 var_56 = 0.0;
    bool var_57;
    const wp::int32 var_58 = 2;
    wp::float32 var_59;
    const wp::float32 var_60 = 0.0;
    bool var_61;
    const wp::int32 var_62 = 0;
    wp::float32 var_63;
    wp::vec_t<3, wp::float32> var_64;
    const wp::int32 var_65 = 1;
    wp::float32 var_66;
    wp::vec_t<3, wp::float32> var_67;
    wp::vec_t<3, wp::float32> var_68;
    const wp::int32 var_69 = 2;
    wp::float32 var_70;
    wp::vec_t<3, wp::float32> var_71;
    wp::vec_t<3, wp::float32> var_72;
    wp::vec_t<3, wp::float32> var_73;
    const wp::int32 var_74 = 1;
    wp::float32 var_75;
    const wp::float32 var_76 = 0.0;
    bool var_77;
    wp::vec_t<3, wp::float32> var_78;
    const wp::int32 var_79 = 0;
    wp::float32 var_80;
    const wp::float32 var_81 = 0.0;
    bool var_82;
    wp::vec_t<3, wp::float32> var_83;
    wp::vec_t<3, wp::float32> var_84;
    wp::float32 var_85;
    wp::vec_t<3, wp::float32> var_86;
    wp::vec_t<3, wp::float32> var_87;
    wp::vec_t<3, wp::float32> var_88;
    wp::vec_t<3, wp::float32> var_89;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float32 var_92;
    wp::vec_t<3, wp::float32> var_93;
    wp::vec_t<3, wp::float32> var_94;
    wp::float32 var_95;
    wp::vec_t<3, wp::float32> var_96;
    wp::vec_t<3, wp::float32> var_97;
    wp::vec_t<3, wp::float32> var_98;
    wp::vec_t<3, wp::float32> var_99;
    const wp::float32 var_100 = 0.0;
    bool var_101;
    wp::vec_t<3, wp::float32> var_102;
    wp::vec_t<3, wp::float32> var_103;
    wp::vec_t<3, wp::float32> var_104;
    const wp::float32 var_105 = 0.0;
    bool var_106;
    wp::vec_t<3, wp::float32> var_107;
    wp::vec_t<3, wp::float32> var_108;
    wp::vec_t<3, wp::float32> var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    //---------
    // forward
    // def _inflate(                                                                          <L 2550>
    // dist = result.dist                                                                     <L 2553>
    var_0 = &((var_result).dist);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // x1 = result.x1                                                                         <L 2554>
    var_3 = &((var_result).x1);
    var_5 = wp::load(var_3);
    var_4 = wp::copy(var_5);
    // x2 = result.x2                                                                         <L 2555>
    var_6 = &((var_result).x2);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // if geomtype1 == GeomType.HFIELD:                                                       <L 2557>
    var_10 = (var_geomtype1 == var_9);
    if (var_10) {
        // v = result.simplex_index1[0]                                                       <L 2558>
        var_11 = &((var_result).simplex_index1);
        var_14 = wp::load(var_11);
        var_13 = wp::extract(var_14, var_12);
        // is_side = bool(False)                                                              <L 2559>
        var_16 = bool(var_15);
        // for i in range(result.dim):                                                        <L 2560>
        var_17 = &((var_result).dim);
        var_19 = wp::load(var_17);
        var_18 = wp::range(var_19);
        start_for_0:;
            if (iter_cmp(var_18) == 0) goto end_for_0;
            var_20 = wp::iter_next(var_18);
            // if result.simplex_index1[i] != v:                                              <L 2561>
            var_21 = &((var_result).simplex_index1);
            var_23 = wp::load(var_21);
            var_22 = wp::extract(var_23, var_20);
            var_24 = (var_22 != var_13);
            if (var_24) {
                // is_side = True                                                             <L 2562>
                // break                                                                      <L 2563>
                wp::assign(var_16, var_25);
                goto end_for_0;
            }
            goto start_for_0;
        end_for_0:;
        // if is_side:                                                                        <L 2565>
        var_26 = wp::copy(var_16);
        if (var_26) {
            // n = wp.vec3(0.0, 0.0, 1.0)                                                     <L 2566>
            var_30 = wp::vec_t<3, wp::float32>(var_27, var_28, var_29);
            // sp = support(geom2, geomtype2, x2)                                             <L 2567>
            var_31 = support_0(var_geom2, var_geomtype2, var_7);
            // x2 = sp.point - margin2 * n                                                    <L 2568>
            var_32 = &((var_31).point);
            var_33 = wp::mul(var_margin2, var_30);
            var_35 = wp::load(var_32);
            var_34 = wp::sub(var_35, var_33);
            // a = geom1.polyvert[3]                                                          <L 2571>
            var_36 = &((var_geom1).polyvert);
            var_39 = wp::load(var_36);
            var_38 = wp::extract(var_39, var_37);
            // b = geom1.polyvert[4]                                                          <L 2572>
            var_40 = &((var_geom1).polyvert);
            var_43 = wp::load(var_40);
            var_42 = wp::extract(var_43, var_41);
            // c = geom1.polyvert[5]                                                          <L 2573>
            var_44 = &((var_geom1).polyvert);
            var_47 = wp::load(var_44);
            var_46 = wp::extract(var_47, var_45);
            // coordinates = _tri_affine_coord(a, b, c, x2)                                   <L 2575>
            var_48 = _tri_affine_coord_0(var_38, var_42, var_46, var_34);
            // if coordinates[0] > 0.0 and coordinates[1] > 0.0 and coordinates[2] > 0.0:       <L 2576>
            var_51 = wp::extract(var_48, var_50);
            var_53 = (var_51 > var_52);
            var_49 = var_53;
            if (var_49) {
                var_55 = wp::extract(var_48, var_54);
                var_57 = (var_55 > var_56);
                var_49 = var_49 && var_57;
            }
            if (var_49) {
                var_59 = wp::extract(var_48, var_58);
                var_61 = (var_59 > var_60);
                var_49 = var_49 && var_61;
            }
            if (var_49) {
                // x1 = coordinates[0] * a + coordinates[1] * b + coordinates[2] * c          <L 2577>
                var_63 = wp::extract(var_48, var_62);
                var_64 = wp::mul(var_63, var_38);
                var_66 = wp::extract(var_48, var_65);
                var_67 = wp::mul(var_66, var_42);
                var_68 = wp::add(var_64, var_67);
                var_70 = wp::extract(var_48, var_69);
                var_71 = wp::mul(var_70, var_46);
                var_72 = wp::add(var_68, var_71);
            }
            else {
                // p = c                                                                      <L 2579>
                var_73 = wp::copy(var_46);
                // p = wp.where(coordinates[1] > 0.0, b, p)                                   <L 2580>
                var_75 = wp::extract(var_48, var_74);
                var_77 = (var_75 > var_76);
                var_78 = wp::where(var_77, var_42, var_73);
                // p = wp.where(coordinates[0] > 0.0, a, p)                                   <L 2581>
                var_80 = wp::extract(var_48, var_79);
                var_82 = (var_80 > var_81);
                var_83 = wp::where(var_82, var_38, var_78);
                // x1 = x2 - wp.dot(x2 - p, n) * n                                            <L 2582>
                var_84 = wp::sub(var_34, var_83);
                var_85 = wp::dot(var_84, var_30);
                var_86 = wp::mul(var_85, var_30);
                var_87 = wp::sub(var_34, var_86);
            }
            var_88 = wp::where(var_49, var_72, var_87);
            // dist = -wp.norm_l2(x1 - x2)                                                    <L 2583>
            var_89 = wp::sub(var_88, var_34);
            var_90 = norm_l2_0(var_89);
            var_91 = wp::neg(var_90);
            // return dist, x1, x2                                                            <L 2584>
            ret_0 = var_91;
            ret_1 = var_88;
            ret_2 = var_34;
            return;
        }
        var_92 = wp::where(var_26, var_91, var_1);
        var_93 = wp::where(var_26, var_88, var_4);
        var_94 = wp::where(var_26, var_34, var_7);
    }
    var_95 = wp::where(var_10, var_92, var_1);
    var_96 = wp::where(var_10, var_93, var_4);
    var_97 = wp::where(var_10, var_94, var_7);
    // n = wp.normalize(x2 - x1)                                                              <L 2586>
    var_98 = wp::sub(var_97, var_96);
    var_99 = wp::normalize(var_98);
    // if margin1 > 0.0:                                                                      <L 2587>
    var_101 = (var_margin1 > var_100);
    if (var_101) {
        // x1 += margin1 * n                                                                  <L 2588>
        var_102 = wp::mul(var_margin1, var_99);
        var_103 = wp::add(var_96, var_102);
    }
    var_104 = wp::where(var_101, var_103, var_96);
    // if margin2 > 0.0:                                                                      <L 2590>
    var_106 = (var_margin2 > var_105);
    if (var_106) {
        // x2 -= margin2 * n                                                                  <L 2591>
        var_107 = wp::mul(var_margin2, var_99);
        var_108 = wp::sub(var_97, var_107);
    }
    var_109 = wp::where(var_106, var_108, var_97);
    // dist -= margin1 + margin2                                                              <L 2592>
    var_110 = wp::add(var_margin1, var_margin2);
    var_111 = wp::sub(var_95, var_110);
    // return dist, x1, x2                                                                    <L 2593>
    ret_0 = var_111;
    ret_1 = var_104;
    ret_2 = var_109;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2632
static void gjk_phase_0(
    wp::float32 var_tolerance,
    wp::float32 var_cutoff,
    wp::int32 var_gjk_iterations,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::vec_t<3, wp::float32> var_x_1,
    wp::vec_t<3, wp::float32> var_x_2,
    bool & ret_0,
    wp::float32 & ret_1,
    wp::int32 & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::vec_t<3, wp::float32> & ret_4,
    GJKResult_8184e255 & ret_5,
    Geom_4022bfa7 & ret_6,
    Geom_4022bfa7 & ret_7)
{
    //---------
    // primal vars
    wp::float32* var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32* var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::vec_t<3, wp::float32>* var_6;
    wp::vec_t<3, wp::float32> var_7;
    wp::vec_t<3, wp::float32> var_8;
    wp::vec_t<3, wp::float32>* var_9;
    wp::vec_t<3, wp::float32> var_10;
    wp::vec_t<3, wp::float32> var_11;
    const wp::float32 var_12 = 0.0;
    const wp::float32 var_13 = 0.0;
    GJKResult_8184e255 var_14;
    bool var_15;
    bool var_16;
    bool var_17;
    const wp::float32 var_18 = 0.0;
    bool var_19;
    const wp::float32 var_20 = 0.0;
    bool var_21;
    bool var_22;
    const wp::int32 var_23 = 2;
    bool var_24;
    const wp::int32 var_25 = 3;
    bool var_26;
    wp::vec_t<3, wp::float32>* var_27;
    const wp::int32 var_28 = 0;
    wp::float32 var_29;
    wp::vec_t<3, wp::float32> var_30;
    const wp::float32 var_31 = 0.5;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::float32 var_34 = 0.0;
    const wp::float32 var_35 = 0.0;
    wp::vec_t<3, wp::float32>* var_36;
    const wp::int32 var_37 = 1;
    wp::float32 var_38;
    wp::vec_t<3, wp::float32> var_39;
    wp::vec_t<3, wp::float32>* var_40;
    const wp::int32 var_41 = 2;
    wp::float32 var_42;
    wp::vec_t<3, wp::float32> var_43;
    wp::vec_t<3, wp::float32> var_44;
    bool var_45;
    const wp::float32 var_46 = 0.5;
    wp::float32 var_47;
    const wp::float32 var_48 = 0.0;
    wp::float32 var_49;
    wp::float32 var_50;
    bool var_51;
    const wp::int32 var_52 = 2;
    bool var_53;
    const wp::int32 var_54 = 3;
    bool var_55;
    wp::vec_t<3, wp::float32>* var_56;
    const wp::int32 var_57 = 0;
    wp::float32 var_58;
    wp::vec_t<3, wp::float32> var_59;
    const wp::float32 var_60 = 0.5;
    wp::float32 var_61;
    wp::float32 var_62;
    const wp::float32 var_63 = 0.0;
    const wp::float32 var_64 = 0.0;
    wp::vec_t<3, wp::float32>* var_65;
    const wp::int32 var_66 = 1;
    wp::float32 var_67;
    wp::vec_t<3, wp::float32> var_68;
    wp::vec_t<3, wp::float32>* var_69;
    const wp::int32 var_70 = 2;
    wp::float32 var_71;
    wp::vec_t<3, wp::float32> var_72;
    wp::vec_t<3, wp::float32> var_73;
    bool var_74;
    const wp::float32 var_75 = 0.5;
    wp::float32 var_76;
    const wp::float32 var_77 = 0.0;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    const wp::float32 var_81 = 0.0;
    bool var_82;
    bool var_83;
    bool var_84;
    bool var_85;
    wp::float32* var_86;
    const wp::float32 var_87 = 0.0;
    bool var_88;
    wp::float32 var_89;
    wp::float32* var_90;
    const wp::float32 var_91 = 0.0;
    bool var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    GJKResult_8184e255 var_96;
    wp::int32* var_97;
    wp::int32 var_98;
    wp::int32 var_99;
    wp::int32* var_100;
    wp::int32 var_101;
    wp::int32 var_102;
    wp::float32* var_103;
    bool var_104;
    wp::float32 var_105;
    wp::float32* var_106;
    const wp::float32 var_107 = 1e+30;
    bool var_108;
    wp::float32 var_109;
    const bool var_110 = false;
    wp::float32* var_111;
    const wp::int32 var_112 = 1;
    wp::vec_t<3, wp::float32>* var_113;
    wp::vec_t<3, wp::float32>* var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::vec_t<3, wp::float32> var_117;
    wp::vec_t<3, wp::float32> var_118;
    wp::vec_t<3, wp::float32> var_119;
    wp::vec_t<3, wp::float32> var_120;
    wp::float32 var_121;
    wp::vec_t<3, wp::float32> var_122;
    wp::vec_t<3, wp::float32> var_123;
    const bool var_124 = false;
    const wp::int32 var_125 = 1;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    bool var_129;
    bool var_130;
    bool var_131;
    wp::float32* var_132;
    const wp::float32 var_133 = 0.0;
    bool var_134;
    wp::float32 var_135;
    wp::float32* var_136;
    const wp::float32 var_137 = 0.0;
    bool var_138;
    wp::float32 var_139;
    GJKResult_8184e255 var_140;
    wp::int32* var_141;
    wp::int32 var_142;
    wp::int32 var_143;
    wp::int32* var_144;
    wp::int32 var_145;
    wp::int32 var_146;
    bool var_147;
    wp::float32* var_148;
    bool var_149;
    wp::float32 var_150;
    wp::int32* var_151;
    const wp::int32 var_152 = 2;
    bool var_153;
    wp::int32 var_154;
    bool* var_155;
    bool var_156;
    const bool var_157 = false;
    wp::float32* var_158;
    const wp::int32 var_159 = 1;
    wp::vec_t<3, wp::float32>* var_160;
    wp::vec_t<3, wp::float32>* var_161;
    wp::float32 var_162;
    wp::float32 var_163;
    wp::vec_t<3, wp::float32> var_164;
    wp::vec_t<3, wp::float32> var_165;
    wp::vec_t<3, wp::float32> var_166;
    wp::vec_t<3, wp::float32> var_167;
    const bool var_168 = true;
    wp::float32* var_169;
    const wp::int32 var_170 = 1;
    wp::vec_t<3, wp::float32>* var_171;
    wp::vec_t<3, wp::float32>* var_172;
    wp::float32 var_173;
    wp::float32 var_174;
    wp::vec_t<3, wp::float32> var_175;
    wp::vec_t<3, wp::float32> var_176;
    wp::vec_t<3, wp::float32> var_177;
    wp::vec_t<3, wp::float32> var_178;
    //---------
    // forward
    // def gjk_phase(                                                                         <L 2633>
    // orig_margin1 = geom1.margin                                                            <L 2646>
    var_0 = &((var_geom1).margin);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // orig_margin2 = geom2.margin                                                            <L 2647>
    var_3 = &((var_geom2).margin);
    var_5 = wp::load(var_3);
    var_4 = wp::copy(var_5);
    // orig_size1 = geom1.size                                                                <L 2648>
    var_6 = &((var_geom1).size);
    var_8 = wp::load(var_6);
    var_7 = wp::copy(var_8);
    // orig_size2 = geom2.size                                                                <L 2649>
    var_9 = &((var_geom2).size);
    var_11 = wp::load(var_9);
    var_10 = wp::copy(var_11);
    // full_margin1 = 0.0                                                                     <L 2650>
    // full_margin2 = 0.0                                                                     <L 2651>
    // empty = GJKResult()                                                                    <L 2652>
    var_14 = GJKResult_8184e255();
    // has_non_hfield_margin = _supports_multiccd(geom1, geom2, geomtype1, geomtype2) and (orig_margin1 > 0.0 or orig_margin2 > 0.0)       <L 2655>
    var_16 = _supports_multiccd_0(var_geom1, var_geom2, var_geomtype1, var_geomtype2);
    var_15 = var_16;
    if (var_15) {
        var_19 = (var_1 > var_18);
        var_17 = var_19;
        if (!var_17) {
            var_21 = (var_4 > var_20);
            var_17 = var_17 || var_21;
        }
        var_15 = var_15 && var_17;
    }
    // if geomtype1 == GeomType.SPHERE or geomtype1 == GeomType.CAPSULE:                      <L 2656>
    var_24 = (var_geomtype1 == var_23);
    var_22 = var_24;
    if (!var_22) {
        var_26 = (var_geomtype1 == var_25);
        var_22 = var_22 || var_26;
    }
    if (var_22) {
        // full_margin1 = geom1.size[0] + 0.5 * orig_margin1                                  <L 2657>
        var_27 = &((var_geom1).size);
        var_30 = wp::load(var_27);
        var_29 = wp::extract(var_30, var_28);
        var_32 = wp::mul(var_31, var_1);
        var_33 = wp::add(var_29, var_32);
        // geom1.margin = 0.0                                                                 <L 2658>
        var_geom1.margin = var_34;
        // geom1.size = wp.vec3(0.0, geom1.size[1], geom1.size[2])                            <L 2659>
        var_36 = &((var_geom1).size);
        var_39 = wp::load(var_36);
        var_38 = wp::extract(var_39, var_37);
        var_40 = &((var_geom1).size);
        var_43 = wp::load(var_40);
        var_42 = wp::extract(var_43, var_41);
        var_44 = wp::vec_t<3, wp::float32>(var_35, var_38, var_42);
        var_geom1.size = var_44;
    }
    else {
        // elif has_non_hfield_margin:                                                        <L 2660>
        var_45 = wp::copy(var_15);
        if (var_45) {
            // full_margin1 = 0.5 * orig_margin1                                              <L 2661>
            var_47 = wp::mul(var_46, var_1);
            // geom1.margin = 0.0                                                             <L 2662>
            var_geom1.margin = var_48;
        }
        var_49 = wp::where(var_45, var_47, var_12);
    }
    var_50 = wp::where(var_22, var_33, var_49);
    // if geomtype2 == GeomType.SPHERE or geomtype2 == GeomType.CAPSULE:                      <L 2664>
    var_53 = (var_geomtype2 == var_52);
    var_51 = var_53;
    if (!var_51) {
        var_55 = (var_geomtype2 == var_54);
        var_51 = var_51 || var_55;
    }
    if (var_51) {
        // full_margin2 = geom2.size[0] + 0.5 * orig_margin2                                  <L 2665>
        var_56 = &((var_geom2).size);
        var_59 = wp::load(var_56);
        var_58 = wp::extract(var_59, var_57);
        var_61 = wp::mul(var_60, var_4);
        var_62 = wp::add(var_58, var_61);
        // geom2.margin = 0.0                                                                 <L 2666>
        var_geom2.margin = var_63;
        // geom2.size = wp.vec3(0.0, geom2.size[1], geom2.size[2])                            <L 2667>
        var_65 = &((var_geom2).size);
        var_68 = wp::load(var_65);
        var_67 = wp::extract(var_68, var_66);
        var_69 = &((var_geom2).size);
        var_72 = wp::load(var_69);
        var_71 = wp::extract(var_72, var_70);
        var_73 = wp::vec_t<3, wp::float32>(var_64, var_67, var_71);
        var_geom2.size = var_73;
    }
    else {
        // elif has_non_hfield_margin:                                                        <L 2668>
        var_74 = wp::copy(var_15);
        if (var_74) {
            // full_margin2 = 0.5 * orig_margin2                                              <L 2669>
            var_76 = wp::mul(var_75, var_4);
            // geom2.margin = 0.0                                                             <L 2670>
            var_geom2.margin = var_77;
        }
        var_78 = wp::where(var_74, var_76, var_13);
    }
    var_79 = wp::where(var_51, var_62, var_78);
    // if full_margin1 + full_margin2 > 0.0:                                                  <L 2672>
    var_80 = wp::add(var_50, var_79);
    var_82 = (var_80 > var_81);
    if (var_82) {
        // is_discrete_shrunk = _discrete_geoms(geomtype1, geomtype2) and (geom1.margin == 0.0 and geom2.margin == 0.0)       <L 2673>
        var_84 = _discrete_geoms_0(var_geomtype1, var_geomtype2);
        var_83 = var_84;
        if (var_83) {
            var_86 = &((var_geom1).margin);
            var_89 = wp::load(var_86);
            var_88 = (var_89 == var_87);
            var_85 = var_88;
            if (var_85) {
                var_90 = &((var_geom2).margin);
                var_93 = wp::load(var_90);
                var_92 = (var_93 == var_91);
                var_85 = var_85 && var_92;
            }
            var_83 = var_83 && var_85;
        }
        // cutoff += full_margin1 + full_margin2                                              <L 2674>
        var_94 = wp::add(var_50, var_79);
        var_95 = wp::add(var_cutoff, var_94);
        // result = gjk(tolerance, gjk_iterations, geom1, geom2, x_1, x_2, geomtype1, geomtype2, cutoff, is_discrete_shrunk)       <L 2675>
        var_96 = gjk_0(var_tolerance, var_gjk_iterations, var_geom1, var_geom2, var_x_1, var_x_2, var_geomtype1, var_geomtype2, var_95, var_83);
        // geom1.index = result.index1                                                        <L 2676>
        var_97 = &((var_96).index1);
        var_99 = wp::load(var_97);
        var_98 = wp::copy(var_99);
        var_geom1.index = var_98;
        // geom2.index = result.index2                                                        <L 2677>
        var_100 = &((var_96).index2);
        var_102 = wp::load(var_100);
        var_101 = wp::copy(var_102);
        var_geom2.index = var_101;
        // if result.dist > tolerance:                                                        <L 2680>
        var_103 = &((var_96).dist);
        var_105 = wp::load(var_103);
        var_104 = (var_105 > var_tolerance);
        if (var_104) {
            // if result.dist == FLOAT_MAX:                                                   <L 2681>
            var_106 = &((var_96).dist);
            var_109 = wp::load(var_106);
            var_108 = (var_109 == var_107);
            if (var_108) {
                // geom1.margin = orig_margin1                                                <L 2682>
                var_geom1.margin = var_1;
                // geom1.size = orig_size1                                                    <L 2683>
                var_geom1.size = var_7;
                // geom2.margin = orig_margin2                                                <L 2684>
                var_geom2.margin = var_4;
                // geom2.size = orig_size2                                                    <L 2685>
                var_geom2.size = var_10;
                // return False, result.dist, 1, result.x1, result.x2, empty, geom1, geom2       <L 2686>
                var_111 = &((var_96).dist);
                var_113 = &((var_96).x1);
                var_114 = &((var_96).x2);
                var_116 = wp::load(var_111);
                var_115 = wp::copy(var_116);
                var_118 = wp::load(var_113);
                var_117 = wp::copy(var_118);
                var_120 = wp::load(var_114);
                var_119 = wp::copy(var_120);
                ret_0 = var_110;
                ret_1 = var_115;
                ret_2 = var_112;
                ret_3 = var_117;
                ret_4 = var_119;
                ret_5 = var_14;
                ret_6 = var_geom1;
                ret_7 = var_geom2;
                return;
            }
            // dist, x1, x2 = _inflate(result, geom1, geom2, geomtype1, geomtype2, full_margin1, full_margin2)       <L 2687>
            _inflate_0(var_96, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_50, var_79, var_121, var_122, var_123);
            // geom1.margin = orig_margin1                                                    <L 2688>
            var_geom1.margin = var_1;
            // geom1.size = orig_size1                                                        <L 2689>
            var_geom1.size = var_7;
            // geom2.margin = orig_margin2                                                    <L 2690>
            var_geom2.margin = var_4;
            // geom2.size = orig_size2                                                        <L 2691>
            var_geom2.size = var_10;
            // return False, dist, 1, x1, x2, result, geom1, geom2                            <L 2692>
            ret_0 = var_124;
            ret_1 = var_121;
            ret_2 = var_125;
            ret_3 = var_122;
            ret_4 = var_123;
            ret_5 = var_96;
            ret_6 = var_geom1;
            ret_7 = var_geom2;
            return;
        }
        // geom1.margin = orig_margin1                                                        <L 2695>
        var_geom1.margin = var_1;
        // geom1.size = orig_size1                                                            <L 2696>
        var_geom1.size = var_7;
        // geom2.margin = orig_margin2                                                        <L 2697>
        var_geom2.margin = var_4;
        // geom2.size = orig_size2                                                            <L 2698>
        var_geom2.size = var_10;
        // cutoff -= full_margin1 + full_margin2                                              <L 2699>
        var_126 = wp::add(var_50, var_79);
        var_127 = wp::sub(var_95, var_126);
    }
    var_128 = wp::where(var_82, var_127, var_cutoff);
    // is_discrete = _discrete_geoms(geomtype1, geomtype2) and (geom1.margin == 0.0 and geom2.margin == 0.0)       <L 2701>
    var_130 = _discrete_geoms_0(var_geomtype1, var_geomtype2);
    var_129 = var_130;
    if (var_129) {
        var_132 = &((var_geom1).margin);
        var_135 = wp::load(var_132);
        var_134 = (var_135 == var_133);
        var_131 = var_134;
        if (var_131) {
            var_136 = &((var_geom2).margin);
            var_139 = wp::load(var_136);
            var_138 = (var_139 == var_137);
            var_131 = var_131 && var_138;
        }
        var_129 = var_129 && var_131;
    }
    // result = gjk(tolerance, gjk_iterations, geom1, geom2, x_1, x_2, geomtype1, geomtype2, cutoff, is_discrete)       <L 2702>
    var_140 = gjk_0(var_tolerance, var_gjk_iterations, var_geom1, var_geom2, var_x_1, var_x_2, var_geomtype1, var_geomtype2, var_128, var_129);
    // geom1.index = result.index1                                                            <L 2703>
    var_141 = &((var_140).index1);
    var_143 = wp::load(var_141);
    var_142 = wp::copy(var_143);
    var_geom1.index = var_142;
    // geom2.index = result.index2                                                            <L 2704>
    var_144 = &((var_140).index2);
    var_146 = wp::load(var_144);
    var_145 = wp::copy(var_146);
    var_geom2.index = var_145;
    // if result.dist > tolerance or result.dim < 2 or result.separated:                      <L 2707>
    var_148 = &((var_140).dist);
    var_150 = wp::load(var_148);
    var_149 = (var_150 > var_tolerance);
    var_147 = var_149;
    if (!var_147) {
        var_151 = &((var_140).dim);
        var_154 = wp::load(var_151);
        var_153 = (var_154 < var_152);
        var_147 = var_147 || var_153;
    }
    if (!var_147) {
        var_155 = &((var_140).separated);
        var_156 = wp::load(var_155);
        var_147 = var_147 || var_156;
    }
    if (var_147) {
        // return False, result.dist, 1, result.x1, result.x2, empty, geom1, geom2            <L 2708>
        var_158 = &((var_140).dist);
        var_160 = &((var_140).x1);
        var_161 = &((var_140).x2);
        var_163 = wp::load(var_158);
        var_162 = wp::copy(var_163);
        var_165 = wp::load(var_160);
        var_164 = wp::copy(var_165);
        var_167 = wp::load(var_161);
        var_166 = wp::copy(var_167);
        ret_0 = var_157;
        ret_1 = var_162;
        ret_2 = var_159;
        ret_3 = var_164;
        ret_4 = var_166;
        ret_5 = var_14;
        ret_6 = var_geom1;
        ret_7 = var_geom2;
        return;
    }
    // return True, result.dist, 1, result.x1, result.x2, result, geom1, geom2                <L 2710>
    var_169 = &((var_140).dist);
    var_171 = &((var_140).x1);
    var_172 = &((var_140).x2);
    var_174 = wp::load(var_169);
    var_173 = wp::copy(var_174);
    var_176 = wp::load(var_171);
    var_175 = wp::copy(var_176);
    var_178 = wp::load(var_172);
    var_177 = wp::copy(var_178);
    ret_0 = var_168;
    ret_1 = var_173;
    ret_2 = var_170;
    ret_3 = var_175;
    ret_4 = var_177;
    ret_5 = var_140;
    ret_6 = var_geom1;
    ret_7 = var_geom2;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2605
static wp::int32 _gjk_simplex_to_epa_0(
    GJKResult_8184e255 var_result,
    wp::array_t<wp::vec_t<3, wp::float32>> var_vert_out,
    wp::array_t<wp::int32> var_vert_index_out,
    wp::array_t<wp::int32> var_face_out)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 1;
    bool var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    wp::int32* var_7;
    const wp::int32 var_8 = 2;
    bool var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 2;
    const wp::int32 var_12 = 0;
    wp::int32 var_13;
    wp::mat_t<4, 3, wp::float32>* var_14;
    const wp::int32 var_15 = 0;
    wp::vec_t<3, wp::float32> var_16;
    wp::mat_t<4, 3, wp::float32> var_17;
    const wp::int32 var_18 = 0;
    wp::mat_t<4, 3, wp::float32>* var_19;
    const wp::int32 var_20 = 0;
    wp::vec_t<3, wp::float32> var_21;
    wp::mat_t<4, 3, wp::float32> var_22;
    const wp::int32 var_23 = 1;
    wp::mat_t<4, 3, wp::float32>* var_24;
    wp::vec_t<3, wp::float32> var_25;
    wp::mat_t<4, 3, wp::float32> var_26;
    const wp::int32 var_27 = 2;
    wp::mat_t<4, 3, wp::float32>* var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::mat_t<4, 3, wp::float32> var_30;
    const wp::int32 var_31 = 3;
    wp::mat_t<4, 3, wp::float32>* var_32;
    wp::vec_t<3, wp::float32> var_33;
    wp::mat_t<4, 3, wp::float32> var_34;
    const wp::int32 var_35 = 4;
    wp::mat_t<4, 3, wp::float32>* var_36;
    wp::vec_t<3, wp::float32> var_37;
    wp::mat_t<4, 3, wp::float32> var_38;
    const wp::int32 var_39 = 5;
    wp::vec_t<4, wp::int32>* var_40;
    const wp::int32 var_41 = 0;
    wp::int32 var_42;
    wp::vec_t<4, wp::int32> var_43;
    const wp::int32 var_44 = 0;
    wp::vec_t<4, wp::int32>* var_45;
    const wp::int32 var_46 = 0;
    wp::int32 var_47;
    wp::vec_t<4, wp::int32> var_48;
    const wp::int32 var_49 = 1;
    wp::vec_t<4, wp::int32>* var_50;
    wp::int32 var_51;
    wp::vec_t<4, wp::int32> var_52;
    const wp::int32 var_53 = 2;
    wp::vec_t<4, wp::int32>* var_54;
    wp::int32 var_55;
    wp::vec_t<4, wp::int32> var_56;
    const wp::int32 var_57 = 3;
    wp::vec_t<4, wp::int32>* var_58;
    wp::int32 var_59;
    wp::vec_t<4, wp::int32> var_60;
    const wp::int32 var_61 = 4;
    wp::vec_t<4, wp::int32>* var_62;
    wp::int32 var_63;
    wp::vec_t<4, wp::int32> var_64;
    const wp::int32 var_65 = 5;
    const wp::int32 var_66 = 0;
    const wp::int32 var_67 = 1;
    const wp::int32 var_68 = 10;
    wp::int32 var_69;
    wp::int32 var_70;
    const wp::int32 var_71 = 2;
    const wp::int32 var_72 = 20;
    wp::int32 var_73;
    wp::int32 var_74;
    const wp::int32 var_75 = 0;
    const wp::int32 var_76 = 0;
    //---------
    // forward
    // def _gjk_simplex_to_epa(                                                               <L 2606>
    // i2 = wp.where(result.dim > 1, 1, 0)                                                    <L 2614>
    var_0 = &((var_result).dim);
    var_3 = wp::load(var_0);
    var_2 = (var_3 > var_1);
    var_6 = wp::where(var_2, var_4, var_5);
    // i3 = wp.where(result.dim > 2, 2, 0)                                                    <L 2615>
    var_7 = &((var_result).dim);
    var_10 = wp::load(var_7);
    var_9 = (var_10 > var_8);
    var_13 = wp::where(var_9, var_11, var_12);
    // vert_out[0] = result.simplex1[0]                                                       <L 2616>
    var_14 = &((var_result).simplex1);
    var_17 = wp::load(var_14);
    var_16 = wp::extract(var_17, var_15);
    wp::array_store(var_vert_out, var_18, var_16);
    // vert_out[1] = result.simplex2[0]                                                       <L 2617>
    var_19 = &((var_result).simplex2);
    var_22 = wp::load(var_19);
    var_21 = wp::extract(var_22, var_20);
    wp::array_store(var_vert_out, var_23, var_21);
    // vert_out[2] = result.simplex1[i2]                                                      <L 2618>
    var_24 = &((var_result).simplex1);
    var_26 = wp::load(var_24);
    var_25 = wp::extract(var_26, var_6);
    wp::array_store(var_vert_out, var_27, var_25);
    // vert_out[3] = result.simplex2[i2]                                                      <L 2619>
    var_28 = &((var_result).simplex2);
    var_30 = wp::load(var_28);
    var_29 = wp::extract(var_30, var_6);
    wp::array_store(var_vert_out, var_31, var_29);
    // vert_out[4] = result.simplex1[i3]                                                      <L 2620>
    var_32 = &((var_result).simplex1);
    var_34 = wp::load(var_32);
    var_33 = wp::extract(var_34, var_13);
    wp::array_store(var_vert_out, var_35, var_33);
    // vert_out[5] = result.simplex2[i3]                                                      <L 2621>
    var_36 = &((var_result).simplex2);
    var_38 = wp::load(var_36);
    var_37 = wp::extract(var_38, var_13);
    wp::array_store(var_vert_out, var_39, var_37);
    // vert_index_out[0] = result.simplex_index1[0]                                           <L 2622>
    var_40 = &((var_result).simplex_index1);
    var_43 = wp::load(var_40);
    var_42 = wp::extract(var_43, var_41);
    wp::array_store(var_vert_index_out, var_44, var_42);
    // vert_index_out[1] = result.simplex_index2[0]                                           <L 2623>
    var_45 = &((var_result).simplex_index2);
    var_48 = wp::load(var_45);
    var_47 = wp::extract(var_48, var_46);
    wp::array_store(var_vert_index_out, var_49, var_47);
    // vert_index_out[2] = result.simplex_index1[i2]                                          <L 2624>
    var_50 = &((var_result).simplex_index1);
    var_52 = wp::load(var_50);
    var_51 = wp::extract(var_52, var_6);
    wp::array_store(var_vert_index_out, var_53, var_51);
    // vert_index_out[3] = result.simplex_index2[i2]                                          <L 2625>
    var_54 = &((var_result).simplex_index2);
    var_56 = wp::load(var_54);
    var_55 = wp::extract(var_56, var_6);
    wp::array_store(var_vert_index_out, var_57, var_55);
    // vert_index_out[4] = result.simplex_index1[i3]                                          <L 2626>
    var_58 = &((var_result).simplex_index1);
    var_60 = wp::load(var_58);
    var_59 = wp::extract(var_60, var_13);
    wp::array_store(var_vert_index_out, var_61, var_59);
    // vert_index_out[5] = result.simplex_index2[i3]                                          <L 2627>
    var_62 = &((var_result).simplex_index2);
    var_64 = wp::load(var_62);
    var_63 = wp::extract(var_64, var_13);
    wp::array_store(var_vert_index_out, var_65, var_63);
    // face_out[0] = 0 + (1 << 10) + (2 << 20)                                                <L 2628>
    var_69 = wp::lshift(var_67, var_68);
    var_70 = wp::add(var_66, var_69);
    var_73 = wp::lshift(var_71, var_72);
    var_74 = wp::add(var_70, var_73);
    wp::array_store(var_face_out, var_75, var_74);
    // return 0                                                                               <L 2629>
    return var_76;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:913
static wp::mat_t<3, 3, wp::float32> _rotmat_0(
    wp::vec_t<3, wp::float32> var_axis)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::int32 var_7 = 2;
    wp::float32 var_8;
    wp::float32 var_9;
    const wp::float32 var_10 = 0.86602540378;
    const wp::float32 var_11 = -0.5;
    wp::mat_t<3, 3, wp::float32> var_12;
    wp::float32 var_13;
    const wp::float32 var_14 = 1.0;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    const wp::int32 var_18 = 0;
    const wp::int32 var_19 = 0;
    wp::float32 var_20;
    const wp::float32 var_21 = 1.0;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    const wp::int32 var_26 = 0;
    const wp::int32 var_27 = 1;
    wp::float32 var_28;
    const wp::float32 var_29 = 1.0;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::int32 var_34 = 0;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    const wp::float32 var_37 = 1.0;
    wp::float32 var_38;
    wp::float32 var_39;
    wp::float32 var_40;
    wp::float32 var_41;
    const wp::int32 var_42 = 1;
    const wp::int32 var_43 = 0;
    wp::float32 var_44;
    const wp::float32 var_45 = 1.0;
    wp::float32 var_46;
    wp::float32 var_47;
    wp::float32 var_48;
    const wp::int32 var_49 = 1;
    const wp::int32 var_50 = 1;
    wp::float32 var_51;
    const wp::float32 var_52 = 1.0;
    wp::float32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    const wp::int32 var_57 = 1;
    const wp::int32 var_58 = 2;
    wp::float32 var_59;
    const wp::float32 var_60 = 1.0;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    const wp::int32 var_65 = 2;
    const wp::int32 var_66 = 0;
    wp::float32 var_67;
    const wp::float32 var_68 = 1.0;
    wp::float32 var_69;
    wp::float32 var_70;
    wp::float32 var_71;
    wp::float32 var_72;
    const wp::int32 var_73 = 2;
    const wp::int32 var_74 = 1;
    wp::float32 var_75;
    const wp::float32 var_76 = 1.0;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    const wp::int32 var_80 = 2;
    const wp::int32 var_81 = 2;
    //---------
    // forward
    // def _rotmat(axis: wp.vec3) -> wp.mat33:                                                <L 914>
    // n = wp.norm_l2(axis)                                                                   <L 915>
    var_0 = norm_l2_0(var_axis);
    // u1 = axis[0] / n                                                                       <L 916>
    var_2 = wp::extract(var_axis, var_1);
    var_3 = wp::div(var_2, var_0);
    // u2 = axis[1] / n                                                                       <L 917>
    var_5 = wp::extract(var_axis, var_4);
    var_6 = wp::div(var_5, var_0);
    // u3 = axis[2] / n                                                                       <L 918>
    var_8 = wp::extract(var_axis, var_7);
    var_9 = wp::div(var_8, var_0);
    // sin = 0.86602540378  # sin(120 deg)                                                    <L 920>
    // cos = -0.5  # cos(120 deg)                                                             <L 921>
    // R = wp.mat33()                                                                         <L 922>
    var_12 = wp::mat_t<3, 3, wp::float32>();
    // R[0, 0] = cos + u1 * u1 * (1.0 - cos)                                                  <L 923>
    var_13 = wp::mul(var_3, var_3);
    var_15 = wp::sub(var_14, var_11);
    var_16 = wp::mul(var_13, var_15);
    var_17 = wp::add(var_11, var_16);
    wp::assign_inplace(var_12, var_18, var_19, var_17);
    // R[0, 1] = u1 * u2 * (1.0 - cos) - u3 * sin                                             <L 924>
    var_20 = wp::mul(var_3, var_6);
    var_22 = wp::sub(var_21, var_11);
    var_23 = wp::mul(var_20, var_22);
    var_24 = wp::mul(var_9, var_10);
    var_25 = wp::sub(var_23, var_24);
    wp::assign_inplace(var_12, var_26, var_27, var_25);
    // R[0, 2] = u1 * u3 * (1.0 - cos) + u2 * sin                                             <L 925>
    var_28 = wp::mul(var_3, var_9);
    var_30 = wp::sub(var_29, var_11);
    var_31 = wp::mul(var_28, var_30);
    var_32 = wp::mul(var_6, var_10);
    var_33 = wp::add(var_31, var_32);
    wp::assign_inplace(var_12, var_34, var_35, var_33);
    // R[1, 0] = u2 * u1 * (1.0 - cos) + u3 * sin                                             <L 926>
    var_36 = wp::mul(var_6, var_3);
    var_38 = wp::sub(var_37, var_11);
    var_39 = wp::mul(var_36, var_38);
    var_40 = wp::mul(var_9, var_10);
    var_41 = wp::add(var_39, var_40);
    wp::assign_inplace(var_12, var_42, var_43, var_41);
    // R[1, 1] = cos + u2 * u2 * (1.0 - cos)                                                  <L 927>
    var_44 = wp::mul(var_6, var_6);
    var_46 = wp::sub(var_45, var_11);
    var_47 = wp::mul(var_44, var_46);
    var_48 = wp::add(var_11, var_47);
    wp::assign_inplace(var_12, var_49, var_50, var_48);
    // R[1, 2] = u2 * u3 * (1.0 - cos) - u1 * sin                                             <L 928>
    var_51 = wp::mul(var_6, var_9);
    var_53 = wp::sub(var_52, var_11);
    var_54 = wp::mul(var_51, var_53);
    var_55 = wp::mul(var_3, var_10);
    var_56 = wp::sub(var_54, var_55);
    wp::assign_inplace(var_12, var_57, var_58, var_56);
    // R[2, 0] = u1 * u3 * (1.0 - cos) - u2 * sin                                             <L 929>
    var_59 = wp::mul(var_3, var_9);
    var_61 = wp::sub(var_60, var_11);
    var_62 = wp::mul(var_59, var_61);
    var_63 = wp::mul(var_6, var_10);
    var_64 = wp::sub(var_62, var_63);
    wp::assign_inplace(var_12, var_65, var_66, var_64);
    // R[2, 1] = u2 * u3 * (1.0 - cos) + u1 * sin                                             <L 930>
    var_67 = wp::mul(var_6, var_9);
    var_69 = wp::sub(var_68, var_11);
    var_70 = wp::mul(var_67, var_69);
    var_71 = wp::mul(var_3, var_10);
    var_72 = wp::add(var_70, var_71);
    wp::assign_inplace(var_12, var_73, var_74, var_72);
    // R[2, 2] = cos + u3 * u3 * (1.0 - cos)                                                  <L 931>
    var_75 = wp::mul(var_9, var_9);
    var_77 = wp::sub(var_76, var_11);
    var_78 = wp::mul(var_75, var_77);
    var_79 = wp::add(var_11, var_78);
    wp::assign_inplace(var_12, var_80, var_81, var_79);
    // return R                                                                               <L 932>
    return var_12;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:275
static void _epa_support_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_idx,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geom1_type,
    wp::int32 var_geom2_type,
    wp::vec_t<3, wp::float32> var_dir,
    wp::int32 & ret_0,
    wp::int32 & ret_1)
{
    //---------
    // primal vars
    SupportPoint_e82efc60 var_0;
    wp::vec_t<3, wp::float32>* var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_4;
    const wp::int32 var_5 = 2;
    wp::int32 var_6;
    wp::array_t<wp::vec_t<3, wp::float32>> var_7;
    wp::int32* var_8;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::array_t<wp::int32>* var_11;
    const wp::int32 var_12 = 2;
    wp::int32 var_13;
    wp::array_t<wp::int32> var_14;
    wp::int32* var_15;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::vec_t<3, wp::float32> var_18;
    SupportPoint_e82efc60 var_19;
    wp::vec_t<3, wp::float32>* var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_23;
    const wp::int32 var_24 = 2;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    wp::int32 var_27;
    wp::array_t<wp::vec_t<3, wp::float32>> var_28;
    wp::int32* var_29;
    wp::int32 var_30;
    wp::int32 var_31;
    wp::array_t<wp::int32>* var_32;
    const wp::int32 var_33 = 2;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::array_t<wp::int32> var_37;
    wp::int32* var_38;
    wp::int32 var_39;
    wp::int32 var_40;
    //---------
    // forward
    // def _epa_support(                                                                      <L 276>
    // sp = support(geom1, geom1_type, dir)                                                   <L 279>
    var_0 = support_0(var_geom1, var_geom1_type, var_dir);
    // pt.vert[2 * idx] = sp.point                                                            <L 280>
    var_1 = &((var_0).point);
    var_3 = wp::load(var_1);
    var_2 = wp::copy(var_3);
    var_4 = &((var_pt).vert);
    var_6 = wp::mul(var_5, var_idx);
    var_7 = wp::load(var_4);
    wp::array_store(var_7, var_6, var_2);
    // pt.vert_index[2 * idx] = sp.vertex_index                                               <L 281>
    var_8 = &((var_0).vertex_index);
    var_10 = wp::load(var_8);
    var_9 = wp::copy(var_10);
    var_11 = &((var_pt).vert_index);
    var_13 = wp::mul(var_12, var_idx);
    var_14 = wp::load(var_11);
    wp::array_store(var_14, var_13, var_9);
    // index1 = sp.cached_index                                                               <L 282>
    var_15 = &((var_0).cached_index);
    var_17 = wp::load(var_15);
    var_16 = wp::copy(var_17);
    // sp = support(geom2, geom2_type, -dir)                                                  <L 284>
    var_18 = wp::neg(var_dir);
    var_19 = support_0(var_geom2, var_geom2_type, var_18);
    // pt.vert[2 * idx + 1] = sp.point                                                        <L 285>
    var_20 = &((var_19).point);
    var_22 = wp::load(var_20);
    var_21 = wp::copy(var_22);
    var_23 = &((var_pt).vert);
    var_25 = wp::mul(var_24, var_idx);
    var_27 = wp::add(var_25, var_26);
    var_28 = wp::load(var_23);
    wp::array_store(var_28, var_27, var_21);
    // pt.vert_index[2 * idx + 1] = sp.vertex_index                                           <L 286>
    var_29 = &((var_19).vertex_index);
    var_31 = wp::load(var_29);
    var_30 = wp::copy(var_31);
    var_32 = &((var_pt).vert_index);
    var_34 = wp::mul(var_33, var_idx);
    var_36 = wp::add(var_34, var_35);
    var_37 = wp::load(var_32);
    wp::array_store(var_37, var_36, var_30);
    // index2 = sp.cached_index                                                               <L 287>
    var_38 = &((var_19).cached_index);
    var_40 = wp::load(var_38);
    var_39 = wp::copy(var_40);
    // return index1, index2                                                                  <L 289>
    ret_0 = var_16;
    ret_1 = var_39;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:249
static wp::float32 _attach_face_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_idx,
    wp::int32 var_v1,
    wp::int32 var_v2,
    wp::int32 var_v3)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::array_t<wp::int32>* var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 0;
    wp::int32 var_4;
    wp::shape_t var_5;
    bool var_6;
    wp::int32 var_7;
    const wp::float32 var_8 = 0.0;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_9;
    const wp::int32 var_10 = 2;
    wp::int32 var_11;
    wp::array_t<wp::vec_t<3, wp::float32>> var_12;
    wp::vec_t<3, wp::float32>* var_13;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_14;
    const wp::int32 var_15 = 2;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::array_t<wp::vec_t<3, wp::float32>> var_19;
    wp::vec_t<3, wp::float32>* var_20;
    wp::vec_t<3, wp::float32> var_21;
    const wp::int32 var_22 = 1;
    wp::vec_t<3, wp::float32> var_23;
    const wp::int32 var_24 = 1;
    wp::vec_t<3, wp::float32> var_25;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_26;
    const wp::int32 var_27 = 2;
    wp::int32 var_28;
    wp::array_t<wp::vec_t<3, wp::float32>> var_29;
    wp::vec_t<3, wp::float32>* var_30;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_31;
    const wp::int32 var_32 = 2;
    wp::int32 var_33;
    const wp::int32 var_34 = 1;
    wp::int32 var_35;
    wp::array_t<wp::vec_t<3, wp::float32>> var_36;
    wp::vec_t<3, wp::float32>* var_37;
    wp::vec_t<3, wp::float32> var_38;
    const wp::int32 var_39 = 1;
    wp::vec_t<3, wp::float32> var_40;
    const wp::int32 var_41 = 1;
    wp::vec_t<3, wp::float32> var_42;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_43;
    const wp::int32 var_44 = 2;
    wp::int32 var_45;
    wp::array_t<wp::vec_t<3, wp::float32>> var_46;
    wp::vec_t<3, wp::float32>* var_47;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_48;
    const wp::int32 var_49 = 2;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::array_t<wp::vec_t<3, wp::float32>> var_53;
    wp::vec_t<3, wp::float32>* var_54;
    wp::vec_t<3, wp::float32> var_55;
    const wp::int32 var_56 = 1;
    wp::vec_t<3, wp::float32> var_57;
    const wp::int32 var_58 = 1;
    wp::vec_t<3, wp::float32> var_59;
    wp::vec_t<3, wp::float32> var_60;
    wp::int32 var_61;
    wp::int32 var_62;
    const wp::float32 var_63 = 0.0;
    wp::vec_t<3, wp::float32>* var_64;
    wp::vec_t<3, wp::float32> var_65;
    wp::vec_t<3, wp::float32> var_66;
    wp::float32 var_67;
    const wp::float32 var_68 = 0.0;
    bool var_69;
    wp::vec_t<3, wp::float32> var_70;
    wp::vec_t<3, wp::float32> var_71;
    const wp::int32 var_72 = 10;
    wp::int32 var_73;
    wp::int32 var_74;
    const wp::int32 var_75 = 20;
    wp::int32 var_76;
    wp::int32 var_77;
    wp::array_t<wp::int32>* var_78;
    wp::array_t<wp::int32> var_79;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_80;
    wp::array_t<wp::vec_t<3, wp::float32>> var_81;
    wp::float32 var_82;
    wp::array_t<wp::float32>* var_83;
    wp::array_t<wp::float32> var_84;
    wp::array_t<wp::float32>* var_85;
    wp::array_t<wp::float32> var_86;
    wp::float32* var_87;
    wp::float32 var_88;
    const wp::int32 var_89 = 1;
    wp::float32 var_90;
    //---------
    // forward
    // def _attach_face(pt: Polytope, idx: int, v1: int, v2: int, v3: int) -> float:          <L 250>
    // if pt.nface == pt.face.shape[0]:                                                       <L 252>
    var_0 = &((var_pt).nface);
    var_1 = &((var_pt).face);
    var_2 = &(var_1->shape);
    var_5 = wp::load(var_2);
    var_4 = wp::extract(var_5, var_3);
    var_7 = wp::load(var_0);
    var_6 = (var_7 == var_4);
    if (var_6) {
        // return 0.0                                                                         <L 253>
        return var_8;
    }
    // p1 = pt.vert[2 * v1] - pt.vert[2 * v1 + 1]                                             <L 256>
    var_9 = &((var_pt).vert);
    var_11 = wp::mul(var_10, var_v1);
    var_12 = wp::load(var_9);
    var_13 = wp::address(var_12, var_11);
    var_14 = &((var_pt).vert);
    var_16 = wp::mul(var_15, var_v1);
    var_18 = wp::add(var_16, var_17);
    var_19 = wp::load(var_14);
    var_20 = wp::address(var_19, var_18);
    var_23 = wp::load(var_13, var_12, var_22);
    var_25 = wp::load(var_20, var_19, var_24);
    var_21 = wp::sub(var_23, var_25);
    // p2 = pt.vert[2 * v2] - pt.vert[2 * v2 + 1]                                             <L 257>
    var_26 = &((var_pt).vert);
    var_28 = wp::mul(var_27, var_v2);
    var_29 = wp::load(var_26);
    var_30 = wp::address(var_29, var_28);
    var_31 = &((var_pt).vert);
    var_33 = wp::mul(var_32, var_v2);
    var_35 = wp::add(var_33, var_34);
    var_36 = wp::load(var_31);
    var_37 = wp::address(var_36, var_35);
    var_40 = wp::load(var_30, var_29, var_39);
    var_42 = wp::load(var_37, var_36, var_41);
    var_38 = wp::sub(var_40, var_42);
    // p3 = pt.vert[2 * v3] - pt.vert[2 * v3 + 1]                                             <L 258>
    var_43 = &((var_pt).vert);
    var_45 = wp::mul(var_44, var_v3);
    var_46 = wp::load(var_43);
    var_47 = wp::address(var_46, var_45);
    var_48 = &((var_pt).vert);
    var_50 = wp::mul(var_49, var_v3);
    var_52 = wp::add(var_50, var_51);
    var_53 = wp::load(var_48);
    var_54 = wp::address(var_53, var_52);
    var_57 = wp::load(var_47, var_46, var_56);
    var_59 = wp::load(var_54, var_53, var_58);
    var_55 = wp::sub(var_57, var_59);
    // r, ret = _project_origin_plane(p3, p2, p1)                                             <L 259>
    _project_origin_plane_0(var_55, var_38, var_21, var_60, var_61);
    // if ret:                                                                                <L 260>
    var_62 = wp::copy(var_61);
    if (var_62) {
        // return 0.0                                                                         <L 261>
        return var_63;
    }
    // if wp.dot(r, p1 - pt.center) < 0.0:                                                    <L 264>
    var_64 = &((var_pt).center);
    var_66 = wp::load(var_64);
    var_65 = wp::sub(var_21, var_66);
    var_67 = wp::dot(var_60, var_65);
    var_69 = (var_67 < var_68);
    if (var_69) {
        // r = -r                                                                             <L 265>
        var_70 = wp::neg(var_60);
    }
    var_71 = wp::where(var_69, var_70, var_60);
    // face = v1 + (v2 << 10) + (v3 << 20)                                                    <L 267>
    var_73 = wp::lshift(var_v2, var_72);
    var_74 = wp::add(var_v1, var_73);
    var_76 = wp::lshift(var_v3, var_75);
    var_77 = wp::add(var_74, var_76);
    // pt.face[idx] = face                                                                    <L 268>
    var_78 = &((var_pt).face);
    var_79 = wp::load(var_78);
    wp::array_store(var_79, var_idx, var_77);
    // pt.face_pr[idx] = r                                                                    <L 269>
    var_80 = &((var_pt).face_pr);
    var_81 = wp::load(var_80);
    wp::array_store(var_81, var_idx, var_71);
    // pt.face_norm2[idx] = wp.dot(r, r)                                                      <L 271>
    var_82 = wp::dot(var_71, var_71);
    var_83 = &((var_pt).face_norm2);
    var_84 = wp::load(var_83);
    wp::array_store(var_84, var_idx, var_82);
    // return pt.face_norm2[idx]                                                              <L 272>
    var_85 = &((var_pt).face_norm2);
    var_86 = wp::load(var_85);
    var_87 = wp::address(var_86, var_idx);
    var_90 = wp::load(var_87, var_86, var_89);
    var_88 = wp::copy(var_90);
    return var_88;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:874
static GJKResult_8184e255 _replace_simplex3_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_v1,
    wp::int32 var_v2,
    wp::int32 var_v3)
{
    //---------
    // primal vars
    GJKResult_8184e255 var_0;
    wp::mat_t<4, 3, wp::float32> var_1;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_2;
    const wp::int32 var_3 = 2;
    wp::int32 var_4;
    wp::array_t<wp::vec_t<3, wp::float32>> var_5;
    wp::vec_t<3, wp::float32>* var_6;
    wp::vec_t<3, wp::float32> var_7;
    const wp::int32 var_8 = 1;
    wp::vec_t<3, wp::float32> var_9;
    const wp::int32 var_10 = 0;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_11;
    const wp::int32 var_12 = 2;
    wp::int32 var_13;
    wp::array_t<wp::vec_t<3, wp::float32>> var_14;
    wp::vec_t<3, wp::float32>* var_15;
    wp::vec_t<3, wp::float32> var_16;
    const wp::int32 var_17 = 1;
    wp::vec_t<3, wp::float32> var_18;
    const wp::int32 var_19 = 1;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_20;
    const wp::int32 var_21 = 2;
    wp::int32 var_22;
    wp::array_t<wp::vec_t<3, wp::float32>> var_23;
    wp::vec_t<3, wp::float32>* var_24;
    wp::vec_t<3, wp::float32> var_25;
    const wp::int32 var_26 = 1;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 2;
    wp::mat_t<4, 3, wp::float32> var_29;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_30;
    const wp::int32 var_31 = 2;
    wp::int32 var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::array_t<wp::vec_t<3, wp::float32>> var_35;
    wp::vec_t<3, wp::float32>* var_36;
    wp::vec_t<3, wp::float32> var_37;
    const wp::int32 var_38 = 1;
    wp::vec_t<3, wp::float32> var_39;
    const wp::int32 var_40 = 0;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_41;
    const wp::int32 var_42 = 2;
    wp::int32 var_43;
    const wp::int32 var_44 = 1;
    wp::int32 var_45;
    wp::array_t<wp::vec_t<3, wp::float32>> var_46;
    wp::vec_t<3, wp::float32>* var_47;
    wp::vec_t<3, wp::float32> var_48;
    const wp::int32 var_49 = 1;
    wp::vec_t<3, wp::float32> var_50;
    const wp::int32 var_51 = 1;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_52;
    const wp::int32 var_53 = 2;
    wp::int32 var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    wp::array_t<wp::vec_t<3, wp::float32>> var_57;
    wp::vec_t<3, wp::float32>* var_58;
    wp::vec_t<3, wp::float32> var_59;
    const wp::int32 var_60 = 1;
    wp::vec_t<3, wp::float32> var_61;
    const wp::int32 var_62 = 2;
    wp::mat_t<4, 3, wp::float32> var_63;
    const wp::int32 var_64 = 0;
    wp::vec_t<3, wp::float32> var_65;
    const wp::int32 var_66 = 0;
    wp::vec_t<3, wp::float32> var_67;
    wp::vec_t<3, wp::float32> var_68;
    const wp::int32 var_69 = 0;
    const wp::int32 var_70 = 1;
    wp::vec_t<3, wp::float32> var_71;
    const wp::int32 var_72 = 1;
    wp::vec_t<3, wp::float32> var_73;
    wp::vec_t<3, wp::float32> var_74;
    const wp::int32 var_75 = 1;
    const wp::int32 var_76 = 2;
    wp::vec_t<3, wp::float32> var_77;
    const wp::int32 var_78 = 2;
    wp::vec_t<3, wp::float32> var_79;
    wp::vec_t<3, wp::float32> var_80;
    const wp::int32 var_81 = 2;
    wp::vec_t<4, wp::int32> var_82;
    wp::array_t<wp::int32>* var_83;
    const wp::int32 var_84 = 2;
    wp::int32 var_85;
    wp::array_t<wp::int32> var_86;
    wp::int32* var_87;
    wp::int32 var_88;
    const wp::int32 var_89 = 1;
    wp::int32 var_90;
    const wp::int32 var_91 = 0;
    wp::array_t<wp::int32>* var_92;
    const wp::int32 var_93 = 2;
    wp::int32 var_94;
    wp::array_t<wp::int32> var_95;
    wp::int32* var_96;
    wp::int32 var_97;
    const wp::int32 var_98 = 1;
    wp::int32 var_99;
    const wp::int32 var_100 = 1;
    wp::array_t<wp::int32>* var_101;
    const wp::int32 var_102 = 2;
    wp::int32 var_103;
    wp::array_t<wp::int32> var_104;
    wp::int32* var_105;
    wp::int32 var_106;
    const wp::int32 var_107 = 1;
    wp::int32 var_108;
    const wp::int32 var_109 = 2;
    wp::vec_t<4, wp::int32> var_110;
    wp::array_t<wp::int32>* var_111;
    const wp::int32 var_112 = 2;
    wp::int32 var_113;
    const wp::int32 var_114 = 1;
    wp::int32 var_115;
    wp::array_t<wp::int32> var_116;
    wp::int32* var_117;
    wp::int32 var_118;
    const wp::int32 var_119 = 1;
    wp::int32 var_120;
    const wp::int32 var_121 = 0;
    wp::array_t<wp::int32>* var_122;
    const wp::int32 var_123 = 2;
    wp::int32 var_124;
    const wp::int32 var_125 = 1;
    wp::int32 var_126;
    wp::array_t<wp::int32> var_127;
    wp::int32* var_128;
    wp::int32 var_129;
    const wp::int32 var_130 = 1;
    wp::int32 var_131;
    const wp::int32 var_132 = 1;
    wp::array_t<wp::int32>* var_133;
    const wp::int32 var_134 = 2;
    wp::int32 var_135;
    const wp::int32 var_136 = 1;
    wp::int32 var_137;
    wp::array_t<wp::int32> var_138;
    wp::int32* var_139;
    wp::int32 var_140;
    const wp::int32 var_141 = 1;
    wp::int32 var_142;
    const wp::int32 var_143 = 2;
    //---------
    // forward
    // def _replace_simplex3(pt: Polytope, v1: int, v2: int, v3: int) -> GJKResult:           <L 875>
    // result = GJKResult()                                                                   <L 876>
    var_0 = GJKResult_8184e255();
    // simplex1 = mat43()                                                                     <L 879>
    var_1 = wp::mat_t<4, 3, wp::float32>();
    // simplex1[0] = pt.vert[2 * v1]                                                          <L 880>
    var_2 = &((var_pt).vert);
    var_4 = wp::mul(var_3, var_v1);
    var_5 = wp::load(var_2);
    var_6 = wp::address(var_5, var_4);
    var_9 = wp::load(var_6, var_5, var_8);
    var_7 = wp::copy(var_9);
    wp::assign_inplace(var_1, var_10, var_7);
    // simplex1[1] = pt.vert[2 * v2]                                                          <L 881>
    var_11 = &((var_pt).vert);
    var_13 = wp::mul(var_12, var_v2);
    var_14 = wp::load(var_11);
    var_15 = wp::address(var_14, var_13);
    var_18 = wp::load(var_15, var_14, var_17);
    var_16 = wp::copy(var_18);
    wp::assign_inplace(var_1, var_19, var_16);
    // simplex1[2] = pt.vert[2 * v3]                                                          <L 882>
    var_20 = &((var_pt).vert);
    var_22 = wp::mul(var_21, var_v3);
    var_23 = wp::load(var_20);
    var_24 = wp::address(var_23, var_22);
    var_27 = wp::load(var_24, var_23, var_26);
    var_25 = wp::copy(var_27);
    wp::assign_inplace(var_1, var_28, var_25);
    // simplex2 = mat43()                                                                     <L 884>
    var_29 = wp::mat_t<4, 3, wp::float32>();
    // simplex2[0] = pt.vert[2 * v1 + 1]                                                      <L 885>
    var_30 = &((var_pt).vert);
    var_32 = wp::mul(var_31, var_v1);
    var_34 = wp::add(var_32, var_33);
    var_35 = wp::load(var_30);
    var_36 = wp::address(var_35, var_34);
    var_39 = wp::load(var_36, var_35, var_38);
    var_37 = wp::copy(var_39);
    wp::assign_inplace(var_29, var_40, var_37);
    // simplex2[1] = pt.vert[2 * v2 + 1]                                                      <L 886>
    var_41 = &((var_pt).vert);
    var_43 = wp::mul(var_42, var_v2);
    var_45 = wp::add(var_43, var_44);
    var_46 = wp::load(var_41);
    var_47 = wp::address(var_46, var_45);
    var_50 = wp::load(var_47, var_46, var_49);
    var_48 = wp::copy(var_50);
    wp::assign_inplace(var_29, var_51, var_48);
    // simplex2[2] = pt.vert[2 * v3 + 1]                                                      <L 887>
    var_52 = &((var_pt).vert);
    var_54 = wp::mul(var_53, var_v3);
    var_56 = wp::add(var_54, var_55);
    var_57 = wp::load(var_52);
    var_58 = wp::address(var_57, var_56);
    var_61 = wp::load(var_58, var_57, var_60);
    var_59 = wp::copy(var_61);
    wp::assign_inplace(var_29, var_62, var_59);
    // simplex = mat43()                                                                      <L 889>
    var_63 = wp::mat_t<4, 3, wp::float32>();
    // simplex[0] = simplex1[0] - simplex2[0]                                                 <L 890>
    var_65 = wp::extract(var_1, var_64);
    var_67 = wp::extract(var_29, var_66);
    var_68 = wp::sub(var_65, var_67);
    wp::assign_inplace(var_63, var_69, var_68);
    // simplex[1] = simplex1[1] - simplex2[1]                                                 <L 891>
    var_71 = wp::extract(var_1, var_70);
    var_73 = wp::extract(var_29, var_72);
    var_74 = wp::sub(var_71, var_73);
    wp::assign_inplace(var_63, var_75, var_74);
    // simplex[2] = simplex1[2] - simplex2[2]                                                 <L 892>
    var_77 = wp::extract(var_1, var_76);
    var_79 = wp::extract(var_29, var_78);
    var_80 = wp::sub(var_77, var_79);
    wp::assign_inplace(var_63, var_81, var_80);
    // simplex_index1 = wp.vec4i()                                                            <L 894>
    var_82 = wp::vec_t<4, wp::int32>();
    // simplex_index1[0] = pt.vert_index[2 * v1]                                              <L 895>
    var_83 = &((var_pt).vert_index);
    var_85 = wp::mul(var_84, var_v1);
    var_86 = wp::load(var_83);
    var_87 = wp::address(var_86, var_85);
    var_90 = wp::load(var_87, var_86, var_89);
    var_88 = wp::copy(var_90);
    wp::assign_inplace(var_82, var_91, var_88);
    // simplex_index1[1] = pt.vert_index[2 * v2]                                              <L 896>
    var_92 = &((var_pt).vert_index);
    var_94 = wp::mul(var_93, var_v2);
    var_95 = wp::load(var_92);
    var_96 = wp::address(var_95, var_94);
    var_99 = wp::load(var_96, var_95, var_98);
    var_97 = wp::copy(var_99);
    wp::assign_inplace(var_82, var_100, var_97);
    // simplex_index1[2] = pt.vert_index[2 * v3]                                              <L 897>
    var_101 = &((var_pt).vert_index);
    var_103 = wp::mul(var_102, var_v3);
    var_104 = wp::load(var_101);
    var_105 = wp::address(var_104, var_103);
    var_108 = wp::load(var_105, var_104, var_107);
    var_106 = wp::copy(var_108);
    wp::assign_inplace(var_82, var_109, var_106);
    // simplex_index2 = wp.vec4i()                                                            <L 899>
    var_110 = wp::vec_t<4, wp::int32>();
    // simplex_index2[0] = pt.vert_index[2 * v1 + 1]                                          <L 900>
    var_111 = &((var_pt).vert_index);
    var_113 = wp::mul(var_112, var_v1);
    var_115 = wp::add(var_113, var_114);
    var_116 = wp::load(var_111);
    var_117 = wp::address(var_116, var_115);
    var_120 = wp::load(var_117, var_116, var_119);
    var_118 = wp::copy(var_120);
    wp::assign_inplace(var_110, var_121, var_118);
    // simplex_index2[1] = pt.vert_index[2 * v2 + 1]                                          <L 901>
    var_122 = &((var_pt).vert_index);
    var_124 = wp::mul(var_123, var_v2);
    var_126 = wp::add(var_124, var_125);
    var_127 = wp::load(var_122);
    var_128 = wp::address(var_127, var_126);
    var_131 = wp::load(var_128, var_127, var_130);
    var_129 = wp::copy(var_131);
    wp::assign_inplace(var_110, var_132, var_129);
    // simplex_index2[2] = pt.vert_index[2 * v3 + 1]                                          <L 902>
    var_133 = &((var_pt).vert_index);
    var_135 = wp::mul(var_134, var_v3);
    var_137 = wp::add(var_135, var_136);
    var_138 = wp::load(var_133);
    var_139 = wp::address(var_138, var_137);
    var_142 = wp::load(var_139, var_138, var_141);
    var_140 = wp::copy(var_142);
    wp::assign_inplace(var_110, var_143, var_140);
    // result.simplex = simplex                                                               <L 904>
    var_0.simplex = var_63;
    // result.simplex1 = simplex1                                                             <L 905>
    var_0.simplex1 = var_1;
    // result.simplex2 = simplex2                                                             <L 906>
    var_0.simplex2 = var_29;
    // result.simplex_index1 = simplex_index1                                                 <L 907>
    var_0.simplex_index1 = var_82;
    // result.simplex_index2 = simplex_index2                                                 <L 908>
    var_0.simplex_index2 = var_110;
    // return result                                                                          <L 910>
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:935
static wp::int32 _ray_triangle_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> var_v4,
    wp::vec_t<3, wp::float32> var_v5)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::float32 var_3;
    wp::vec_t<3, wp::float32> var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<3, wp::float32> var_6;
    wp::float32 var_7;
    wp::vec_t<3, wp::float32> var_8;
    wp::vec_t<3, wp::float32> var_9;
    wp::vec_t<3, wp::float32> var_10;
    wp::float32 var_11;
    bool var_12;
    const wp::float32 var_13 = 0.0;
    bool var_14;
    const wp::float32 var_15 = 0.0;
    bool var_16;
    const wp::float32 var_17 = 0.0;
    bool var_18;
    const wp::int32 var_19 = 1;
    bool var_20;
    const wp::float32 var_21 = 0.0;
    bool var_22;
    const wp::float32 var_23 = 0.0;
    bool var_24;
    const wp::float32 var_25 = 0.0;
    bool var_26;
    const wp::int32 var_27 = -1;
    const wp::int32 var_28 = 0;
    //---------
    // forward
    // def _ray_triangle(v1: wp.vec3, v2: wp.vec3, v3: wp.vec3, v4: wp.vec3, v5: wp.vec3) -> int:       <L 936>
    // vol1 = _det3(v3 - v1, v4 - v1, v2 - v1)                                                <L 937>
    var_0 = wp::sub(var_v3, var_v1);
    var_1 = wp::sub(var_v4, var_v1);
    var_2 = wp::sub(var_v2, var_v1);
    var_3 = _det3_0(var_0, var_1, var_2);
    // vol2 = _det3(v4 - v1, v5 - v1, v2 - v1)                                                <L 938>
    var_4 = wp::sub(var_v4, var_v1);
    var_5 = wp::sub(var_v5, var_v1);
    var_6 = wp::sub(var_v2, var_v1);
    var_7 = _det3_0(var_4, var_5, var_6);
    // vol3 = _det3(v5 - v1, v3 - v1, v2 - v1)                                                <L 939>
    var_8 = wp::sub(var_v5, var_v1);
    var_9 = wp::sub(var_v3, var_v1);
    var_10 = wp::sub(var_v2, var_v1);
    var_11 = _det3_0(var_8, var_9, var_10);
    // if vol1 >= 0.0 and vol2 >= 0.0 and vol3 >= 0.0:                                        <L 941>
    var_14 = (var_3 >= var_13);
    var_12 = var_14;
    if (var_12) {
        var_16 = (var_7 >= var_15);
        var_12 = var_12 && var_16;
    }
    if (var_12) {
        var_18 = (var_11 >= var_17);
        var_12 = var_12 && var_18;
    }
    if (var_12) {
        // return 1                                                                           <L 942>
        return var_19;
    }
    // if vol1 <= 0.0 and vol2 <= 0.0 and vol3 <= 0.0:                                        <L 943>
    var_22 = (var_3 <= var_21);
    var_20 = var_22;
    if (var_20) {
        var_24 = (var_7 <= var_23);
        var_20 = var_20 && var_24;
    }
    if (var_20) {
        var_26 = (var_11 <= var_25);
        var_20 = var_20 && var_26;
    }
    if (var_20) {
        // return -1                                                                          <L 944>
        return var_27;
    }
    // return 0                                                                               <L 945>
    return var_28;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1049
static void _polytope2_0(
    Polytope_10582b13 var_pt,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::mat_t<4, 3, wp::float32> var_simplex1,
    wp::mat_t<4, 3, wp::float32> var_simplex2,
    wp::vec_t<4, wp::int32> var_simplex_index1,
    wp::vec_t<4, wp::int32> var_simplex_index2,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    Polytope_10582b13 & ret_0,
    GJKResult_8184e255 & ret_1)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    wp::vec_t<3, wp::float32> var_1;
    const wp::int32 var_2 = 0;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    const wp::float32 var_5 = 0.5;
    const wp::int32 var_6 = 0;
    wp::vec_t<3, wp::float32> var_7;
    const wp::int32 var_8 = 1;
    wp::vec_t<3, wp::float32> var_9;
    wp::vec_t<3, wp::float32> var_10;
    wp::vec_t<3, wp::float32> var_11;
    const wp::float32 var_12 = 1e+30;
    wp::float32 var_13;
    const wp::int32 var_14 = 0;
    const wp::int32 var_15 = 0;
    wp::float32 var_16;
    wp::float32 var_17;
    bool var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::int32 var_21;
    wp::float32 var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::float32 var_25;
    wp::float32 var_26;
    bool var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    wp::int32 var_30;
    wp::float32 var_31;
    wp::int32 var_32;
    const wp::int32 var_33 = 2;
    wp::float32 var_34;
    wp::float32 var_35;
    bool var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::int32 var_39;
    wp::float32 var_40;
    wp::int32 var_41;
    const wp::float32 var_42 = 0.0;
    const wp::float32 var_43 = 0.0;
    const wp::float32 var_44 = 0.0;
    wp::vec_t<3, wp::float32> var_45;
    const wp::float32 var_46 = 1.0;
    wp::vec_t<3, wp::float32> var_47;
    wp::mat_t<3, 3, wp::float32> var_48;
    wp::vec_t<3, wp::float32> var_49;
    wp::vec_t<3, wp::float32> var_50;
    const wp::int32 var_51 = 0;
    wp::vec_t<3, wp::float32> var_52;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_53;
    const wp::int32 var_54 = 0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_55;
    const wp::int32 var_56 = 0;
    wp::vec_t<3, wp::float32> var_57;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_58;
    const wp::int32 var_59 = 1;
    wp::array_t<wp::vec_t<3, wp::float32>> var_60;
    const wp::int32 var_61 = 1;
    wp::vec_t<3, wp::float32> var_62;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_63;
    const wp::int32 var_64 = 2;
    wp::array_t<wp::vec_t<3, wp::float32>> var_65;
    const wp::int32 var_66 = 1;
    wp::vec_t<3, wp::float32> var_67;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_68;
    const wp::int32 var_69 = 3;
    wp::array_t<wp::vec_t<3, wp::float32>> var_70;
    const wp::int32 var_71 = 0;
    wp::int32 var_72;
    wp::array_t<wp::int32>* var_73;
    const wp::int32 var_74 = 0;
    wp::array_t<wp::int32> var_75;
    const wp::int32 var_76 = 0;
    wp::int32 var_77;
    wp::array_t<wp::int32>* var_78;
    const wp::int32 var_79 = 1;
    wp::array_t<wp::int32> var_80;
    const wp::int32 var_81 = 1;
    wp::int32 var_82;
    wp::array_t<wp::int32>* var_83;
    const wp::int32 var_84 = 2;
    wp::array_t<wp::int32> var_85;
    const wp::int32 var_86 = 1;
    wp::int32 var_87;
    wp::array_t<wp::int32>* var_88;
    const wp::int32 var_89 = 3;
    wp::array_t<wp::int32> var_90;
    const wp::int32 var_91 = 2;
    wp::float32 var_92;
    wp::vec_t<3, wp::float32> var_93;
    wp::int32 var_94;
    wp::int32 var_95;
    const wp::int32 var_96 = 3;
    wp::float32 var_97;
    wp::vec_t<3, wp::float32> var_98;
    wp::int32 var_99;
    wp::int32 var_100;
    const wp::int32 var_101 = 4;
    wp::float32 var_102;
    wp::vec_t<3, wp::float32> var_103;
    wp::int32 var_104;
    wp::int32 var_105;
    const wp::int32 var_106 = 0;
    const wp::int32 var_107 = 0;
    const wp::int32 var_108 = 2;
    const wp::int32 var_109 = 3;
    wp::float32 var_110;
    const wp::float32 var_111 = 1e-10;
    bool var_112;
    const wp::int32 var_113 = -1;
    const wp::int32 var_114 = 0;
    const wp::int32 var_115 = 2;
    const wp::int32 var_116 = 3;
    GJKResult_8184e255 var_117;
    const wp::int32 var_118 = 1;
    const wp::int32 var_119 = 0;
    const wp::int32 var_120 = 4;
    const wp::int32 var_121 = 2;
    wp::float32 var_122;
    bool var_123;
    const wp::int32 var_124 = -1;
    const wp::int32 var_125 = 0;
    const wp::int32 var_126 = 4;
    const wp::int32 var_127 = 2;
    GJKResult_8184e255 var_128;
    const wp::int32 var_129 = 2;
    const wp::int32 var_130 = 0;
    const wp::int32 var_131 = 3;
    const wp::int32 var_132 = 4;
    wp::float32 var_133;
    bool var_134;
    const wp::int32 var_135 = -1;
    const wp::int32 var_136 = 0;
    const wp::int32 var_137 = 3;
    const wp::int32 var_138 = 4;
    GJKResult_8184e255 var_139;
    const wp::int32 var_140 = 3;
    const wp::int32 var_141 = 1;
    const wp::int32 var_142 = 3;
    const wp::int32 var_143 = 2;
    wp::float32 var_144;
    bool var_145;
    const wp::int32 var_146 = -1;
    const wp::int32 var_147 = 1;
    const wp::int32 var_148 = 3;
    const wp::int32 var_149 = 2;
    GJKResult_8184e255 var_150;
    const wp::int32 var_151 = 4;
    const wp::int32 var_152 = 1;
    const wp::int32 var_153 = 2;
    const wp::int32 var_154 = 4;
    wp::float32 var_155;
    bool var_156;
    const wp::int32 var_157 = -1;
    const wp::int32 var_158 = 1;
    const wp::int32 var_159 = 2;
    const wp::int32 var_160 = 4;
    GJKResult_8184e255 var_161;
    const wp::int32 var_162 = 5;
    const wp::int32 var_163 = 1;
    const wp::int32 var_164 = 4;
    const wp::int32 var_165 = 3;
    wp::float32 var_166;
    bool var_167;
    const wp::int32 var_168 = -1;
    const wp::int32 var_169 = 1;
    const wp::int32 var_170 = 4;
    const wp::int32 var_171 = 3;
    GJKResult_8184e255 var_172;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_173;
    const wp::int32 var_174 = 4;
    wp::array_t<wp::vec_t<3, wp::float32>> var_175;
    wp::vec_t<3, wp::float32>* var_176;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_177;
    const wp::int32 var_178 = 5;
    wp::array_t<wp::vec_t<3, wp::float32>> var_179;
    wp::vec_t<3, wp::float32>* var_180;
    wp::vec_t<3, wp::float32> var_181;
    const wp::int32 var_182 = 1;
    wp::vec_t<3, wp::float32> var_183;
    const wp::int32 var_184 = 1;
    wp::vec_t<3, wp::float32> var_185;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_186;
    const wp::int32 var_187 = 6;
    wp::array_t<wp::vec_t<3, wp::float32>> var_188;
    wp::vec_t<3, wp::float32>* var_189;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_190;
    const wp::int32 var_191 = 7;
    wp::array_t<wp::vec_t<3, wp::float32>> var_192;
    wp::vec_t<3, wp::float32>* var_193;
    wp::vec_t<3, wp::float32> var_194;
    const wp::int32 var_195 = 1;
    wp::vec_t<3, wp::float32> var_196;
    const wp::int32 var_197 = 1;
    wp::vec_t<3, wp::float32> var_198;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_199;
    const wp::int32 var_200 = 8;
    wp::array_t<wp::vec_t<3, wp::float32>> var_201;
    wp::vec_t<3, wp::float32>* var_202;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_203;
    const wp::int32 var_204 = 9;
    wp::array_t<wp::vec_t<3, wp::float32>> var_205;
    wp::vec_t<3, wp::float32>* var_206;
    wp::vec_t<3, wp::float32> var_207;
    const wp::int32 var_208 = 1;
    wp::vec_t<3, wp::float32> var_209;
    const wp::int32 var_210 = 1;
    wp::vec_t<3, wp::float32> var_211;
    const wp::int32 var_212 = 0;
    wp::vec_t<3, wp::float32> var_213;
    const wp::int32 var_214 = 1;
    wp::vec_t<3, wp::float32> var_215;
    wp::int32 var_216;
    bool var_217;
    const wp::int32 var_218 = 1;
    GJKResult_8184e255 var_219;
    const wp::int32 var_220 = 5;
    const wp::int32 var_221 = 6;
    const wp::int32 var_222 = 0;
    GJKResult_8184e255 var_223;
    //---------
    // forward
    // def _polytope2(                                                                        <L 1050>
    // diff = simplex[1] - simplex[0]                                                         <L 1064>
    var_1 = wp::extract(var_simplex, var_0);
    var_3 = wp::extract(var_simplex, var_2);
    var_4 = wp::sub(var_1, var_3);
    // pt.center = 0.5 * (simplex[0] + simplex[1])                                            <L 1067>
    var_7 = wp::extract(var_simplex, var_6);
    var_9 = wp::extract(var_simplex, var_8);
    var_10 = wp::add(var_7, var_9);
    var_11 = wp::mul(var_5, var_10);
    var_pt.center = var_11;
    // value = FLOAT_MAX                                                                      <L 1070>
    var_13 = wp::copy(var_12);
    // index = 0                                                                              <L 1071>
    // for i in range(3):                                                                     <L 1072>
    // if wp.abs(diff[i]) < value:                                                            <L 1073>
    var_16 = wp::extract(var_4, var_15);
    var_17 = wp::abs(var_16);
    var_18 = (var_17 < var_13);
    if (var_18) {
        // value = wp.abs(diff[i])                                                            <L 1074>
        var_19 = wp::extract(var_4, var_15);
        var_20 = wp::abs(var_19);
        // index = i                                                                          <L 1075>
        var_21 = wp::copy(var_15);
    }
    var_22 = wp::where(var_18, var_20, var_13);
    var_23 = wp::where(var_18, var_21, var_14);
    // if wp.abs(diff[i]) < value:                                                            <L 1073>
    var_25 = wp::extract(var_4, var_24);
    var_26 = wp::abs(var_25);
    var_27 = (var_26 < var_22);
    if (var_27) {
        // value = wp.abs(diff[i])                                                            <L 1074>
        var_28 = wp::extract(var_4, var_24);
        var_29 = wp::abs(var_28);
        // index = i                                                                          <L 1075>
        var_30 = wp::copy(var_24);
    }
    var_31 = wp::where(var_27, var_29, var_22);
    var_32 = wp::where(var_27, var_30, var_23);
    // if wp.abs(diff[i]) < value:                                                            <L 1073>
    var_34 = wp::extract(var_4, var_33);
    var_35 = wp::abs(var_34);
    var_36 = (var_35 < var_31);
    if (var_36) {
        // value = wp.abs(diff[i])                                                            <L 1074>
        var_37 = wp::extract(var_4, var_33);
        var_38 = wp::abs(var_37);
        // index = i                                                                          <L 1075>
        var_39 = wp::copy(var_33);
    }
    var_40 = wp::where(var_36, var_38, var_31);
    var_41 = wp::where(var_36, var_39, var_32);
    // e = wp.vec3(0.0, 0.0, 0.0)                                                             <L 1078>
    var_45 = wp::vec_t<3, wp::float32>(var_42, var_43, var_44);
    // e[index] = 1.0                                                                         <L 1079>
    wp::assign_inplace(var_45, var_41, var_46);
    // d1 = wp.cross(e, diff)                                                                 <L 1080>
    var_47 = wp::cross(var_45, var_4);
    // R = _rotmat(diff)                                                                      <L 1083>
    var_48 = _rotmat_0(var_4);
    // d2 = R @ d1                                                                            <L 1084>
    var_49 = wp::mul(var_48, var_47);
    // d3 = R @ d2                                                                            <L 1085>
    var_50 = wp::mul(var_48, var_49);
    // pt.vert[0] = simplex1[0]                                                               <L 1088>
    var_52 = wp::extract(var_simplex1, var_51);
    var_53 = &((var_pt).vert);
    var_55 = wp::load(var_53);
    wp::array_store(var_55, var_54, var_52);
    // pt.vert[1] = simplex2[0]                                                               <L 1089>
    var_57 = wp::extract(var_simplex2, var_56);
    var_58 = &((var_pt).vert);
    var_60 = wp::load(var_58);
    wp::array_store(var_60, var_59, var_57);
    // pt.vert[2] = simplex1[1]                                                               <L 1090>
    var_62 = wp::extract(var_simplex1, var_61);
    var_63 = &((var_pt).vert);
    var_65 = wp::load(var_63);
    wp::array_store(var_65, var_64, var_62);
    // pt.vert[3] = simplex2[1]                                                               <L 1091>
    var_67 = wp::extract(var_simplex2, var_66);
    var_68 = &((var_pt).vert);
    var_70 = wp::load(var_68);
    wp::array_store(var_70, var_69, var_67);
    // pt.vert_index[0] = simplex_index1[0]                                                   <L 1093>
    var_72 = wp::extract(var_simplex_index1, var_71);
    var_73 = &((var_pt).vert_index);
    var_75 = wp::load(var_73);
    wp::array_store(var_75, var_74, var_72);
    // pt.vert_index[1] = simplex_index2[0]                                                   <L 1094>
    var_77 = wp::extract(var_simplex_index2, var_76);
    var_78 = &((var_pt).vert_index);
    var_80 = wp::load(var_78);
    wp::array_store(var_80, var_79, var_77);
    // pt.vert_index[2] = simplex_index1[1]                                                   <L 1095>
    var_82 = wp::extract(var_simplex_index1, var_81);
    var_83 = &((var_pt).vert_index);
    var_85 = wp::load(var_83);
    wp::array_store(var_85, var_84, var_82);
    // pt.vert_index[3] = simplex_index2[1]                                                   <L 1096>
    var_87 = wp::extract(var_simplex_index2, var_86);
    var_88 = &((var_pt).vert_index);
    var_90 = wp::load(var_88);
    wp::array_store(var_90, var_89, var_87);
    // _epa_support(pt, 2, geom1, geom2, geomtype1, geomtype2, d1 / wp.norm_l2(d1))           <L 1098>
    var_92 = norm_l2_0(var_47);
    var_93 = wp::div(var_47, var_92);
    _epa_support_0(var_pt, var_91, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_93, var_94, var_95);
    // _epa_support(pt, 3, geom1, geom2, geomtype1, geomtype2, d2 / wp.norm_l2(d2))           <L 1099>
    var_97 = norm_l2_0(var_49);
    var_98 = wp::div(var_49, var_97);
    _epa_support_0(var_pt, var_96, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_98, var_99, var_100);
    // _epa_support(pt, 4, geom1, geom2, geomtype1, geomtype2, d3 / wp.norm_l2(d3))           <L 1100>
    var_102 = norm_l2_0(var_50);
    var_103 = wp::div(var_50, var_102);
    _epa_support_0(var_pt, var_101, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_103, var_104, var_105);
    // if _attach_face(pt, 0, 0, 2, 3) < MIN_DIST2:                                           <L 1103>
    var_110 = _attach_face_0(var_pt, var_106, var_107, var_108, var_109);
    var_112 = (var_110 < var_111);
    if (var_112) {
        // pt.status = -1                                                                     <L 1104>
        var_pt.status = var_113;
        // return pt, _replace_simplex3(pt, 0, 2, 3)                                          <L 1105>
        var_117 = _replace_simplex3_0(var_pt, var_114, var_115, var_116);
        ret_0 = var_pt;
        ret_1 = var_117;
        return;
    }
    // if _attach_face(pt, 1, 0, 4, 2) < MIN_DIST2:                                           <L 1107>
    var_122 = _attach_face_0(var_pt, var_118, var_119, var_120, var_121);
    var_123 = (var_122 < var_111);
    if (var_123) {
        // pt.status = -1                                                                     <L 1108>
        var_pt.status = var_124;
        // return pt, _replace_simplex3(pt, 0, 4, 2)                                          <L 1109>
        var_128 = _replace_simplex3_0(var_pt, var_125, var_126, var_127);
        ret_0 = var_pt;
        ret_1 = var_128;
        return;
    }
    // if _attach_face(pt, 2, 0, 3, 4) < MIN_DIST2:                                           <L 1111>
    var_133 = _attach_face_0(var_pt, var_129, var_130, var_131, var_132);
    var_134 = (var_133 < var_111);
    if (var_134) {
        // pt.status = -1                                                                     <L 1112>
        var_pt.status = var_135;
        // return pt, _replace_simplex3(pt, 0, 3, 4)                                          <L 1113>
        var_139 = _replace_simplex3_0(var_pt, var_136, var_137, var_138);
        ret_0 = var_pt;
        ret_1 = var_139;
        return;
    }
    // if _attach_face(pt, 3, 1, 3, 2) < MIN_DIST2:                                           <L 1115>
    var_144 = _attach_face_0(var_pt, var_140, var_141, var_142, var_143);
    var_145 = (var_144 < var_111);
    if (var_145) {
        // pt.status = -1                                                                     <L 1116>
        var_pt.status = var_146;
        // return pt, _replace_simplex3(pt, 1, 3, 2)                                          <L 1117>
        var_150 = _replace_simplex3_0(var_pt, var_147, var_148, var_149);
        ret_0 = var_pt;
        ret_1 = var_150;
        return;
    }
    // if _attach_face(pt, 4, 1, 2, 4) < MIN_DIST2:                                           <L 1119>
    var_155 = _attach_face_0(var_pt, var_151, var_152, var_153, var_154);
    var_156 = (var_155 < var_111);
    if (var_156) {
        // pt.status = -1                                                                     <L 1120>
        var_pt.status = var_157;
        // return pt, _replace_simplex3(pt, 1, 2, 4)                                          <L 1121>
        var_161 = _replace_simplex3_0(var_pt, var_158, var_159, var_160);
        ret_0 = var_pt;
        ret_1 = var_161;
        return;
    }
    // if _attach_face(pt, 5, 1, 4, 3) < MIN_DIST2:                                           <L 1123>
    var_166 = _attach_face_0(var_pt, var_162, var_163, var_164, var_165);
    var_167 = (var_166 < var_111);
    if (var_167) {
        // pt.status = -1                                                                     <L 1124>
        var_pt.status = var_168;
        // return pt, _replace_simplex3(pt, 1, 4, 3)                                          <L 1125>
        var_172 = _replace_simplex3_0(var_pt, var_169, var_170, var_171);
        ret_0 = var_pt;
        ret_1 = var_172;
        return;
    }
    // v2 = pt.vert[4] - pt.vert[5]                                                           <L 1128>
    var_173 = &((var_pt).vert);
    var_175 = wp::load(var_173);
    var_176 = wp::address(var_175, var_174);
    var_177 = &((var_pt).vert);
    var_179 = wp::load(var_177);
    var_180 = wp::address(var_179, var_178);
    var_183 = wp::load(var_176, var_175, var_182);
    var_185 = wp::load(var_180, var_179, var_184);
    var_181 = wp::sub(var_183, var_185);
    // v3 = pt.vert[6] - pt.vert[7]                                                           <L 1129>
    var_186 = &((var_pt).vert);
    var_188 = wp::load(var_186);
    var_189 = wp::address(var_188, var_187);
    var_190 = &((var_pt).vert);
    var_192 = wp::load(var_190);
    var_193 = wp::address(var_192, var_191);
    var_196 = wp::load(var_189, var_188, var_195);
    var_198 = wp::load(var_193, var_192, var_197);
    var_194 = wp::sub(var_196, var_198);
    // v4 = pt.vert[8] - pt.vert[9]                                                           <L 1130>
    var_199 = &((var_pt).vert);
    var_201 = wp::load(var_199);
    var_202 = wp::address(var_201, var_200);
    var_203 = &((var_pt).vert);
    var_205 = wp::load(var_203);
    var_206 = wp::address(var_205, var_204);
    var_209 = wp::load(var_202, var_201, var_208);
    var_211 = wp::load(var_206, var_205, var_210);
    var_207 = wp::sub(var_209, var_211);
    // if not _ray_triangle(simplex[0], simplex[1], v2, v3, v4):                              <L 1131>
    var_213 = wp::extract(var_simplex, var_212);
    var_215 = wp::extract(var_simplex, var_214);
    var_216 = _ray_triangle_0(var_213, var_215, var_181, var_194, var_207);
    var_217 = wp::unot(var_216);
    if (var_217) {
        // pt.status = 1                                                                      <L 1132>
        var_pt.status = var_218;
        // return pt, GJKResult()                                                             <L 1133>
        var_219 = GJKResult_8184e255();
        ret_0 = var_pt;
        ret_1 = var_219;
        return;
    }
    // pt.nvert = 5                                                                           <L 1136>
    var_pt.nvert = var_220;
    // pt.nface = 6                                                                           <L 1137>
    var_pt.nface = var_221;
    // pt.status = 0                                                                          <L 1138>
    var_pt.status = var_222;
    // return pt, GJKResult()                                                                 <L 1139>
    var_223 = GJKResult_8184e255();
    ret_0 = var_pt;
    ret_1 = var_223;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:801
static bool _same_side_0(
    wp::vec_t<3, wp::float32> var_p0,
    wp::vec_t<3, wp::float32> var_p1,
    wp::vec_t<3, wp::float32> var_p2,
    wp::vec_t<3, wp::float32> var_p3)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::float32 var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::float32 var_6;
    bool var_7;
    bool var_8;
    const wp::float32 var_9 = 0.0;
    bool var_10;
    const wp::float32 var_11 = 0.0;
    bool var_12;
    bool var_13;
    const wp::float32 var_14 = 0.0;
    bool var_15;
    const wp::float32 var_16 = 0.0;
    bool var_17;
    //---------
    // forward
    // def _same_side(p0: wp.vec3, p1: wp.vec3, p2: wp.vec3, p3: wp.vec3) -> bool:            <L 802>
    // n = wp.cross(p1 - p0, p2 - p0)                                                         <L 803>
    var_0 = wp::sub(var_p1, var_p0);
    var_1 = wp::sub(var_p2, var_p0);
    var_2 = wp::cross(var_0, var_1);
    // dot1 = wp.dot(n, p3 - p0)                                                              <L 804>
    var_3 = wp::sub(var_p3, var_p0);
    var_4 = wp::dot(var_2, var_3);
    // dot2 = wp.dot(n, -p0)                                                                  <L 805>
    var_5 = wp::neg(var_p0);
    var_6 = wp::dot(var_2, var_5);
    // return (dot1 > 0.0 and dot2 > 0.0) or (dot1 < 0.0 and dot2 < 0.0)                      <L 806>
    var_10 = (var_4 > var_9);
    var_8 = var_10;
    if (var_8) {
        var_12 = (var_6 > var_11);
        var_8 = var_8 && var_12;
    }
    var_7 = var_8;
    if (!var_7) {
        var_15 = (var_4 < var_14);
        var_13 = var_15;
        if (var_13) {
            var_17 = (var_6 < var_16);
            var_13 = var_13 && var_17;
        }
        var_7 = var_7 || var_13;
    }
    return var_7;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:809
static bool _test_tetra_0(
    wp::vec_t<3, wp::float32> var_p0,
    wp::vec_t<3, wp::float32> var_p1,
    wp::vec_t<3, wp::float32> var_p2,
    wp::vec_t<3, wp::float32> var_p3)
{
    //---------
    // primal vars
    bool var_0;
    bool var_1;
    bool var_2;
    bool var_3;
    bool var_4;
    //---------
    // forward
    // def _test_tetra(p0: wp.vec3, p1: wp.vec3, p2: wp.vec3, p3: wp.vec3) -> bool:           <L 810>
    // return _same_side(p0, p1, p2, p3) and _same_side(p1, p2, p3, p0) and _same_side(p2, p3, p0, p1) and _same_side(p3, p0, p1, p2)       <L 811>
    var_1 = _same_side_0(var_p0, var_p1, var_p2, var_p3);
    var_0 = var_1;
    if (var_0) {
        var_2 = _same_side_0(var_p1, var_p2, var_p3, var_p0);
        var_0 = var_0 && var_2;
    }
    if (var_0) {
        var_3 = _same_side_0(var_p2, var_p3, var_p0, var_p1);
        var_0 = var_0 && var_3;
    }
    if (var_0) {
        var_4 = _same_side_0(var_p3, var_p0, var_p1, var_p2);
        var_0 = var_0 && var_4;
    }
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1235
static void _polytope4_0(
    Polytope_10582b13 var_pt,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::mat_t<4, 3, wp::float32> var_simplex1,
    wp::mat_t<4, 3, wp::float32> var_simplex2,
    wp::vec_t<4, wp::int32> var_simplex_index1,
    wp::vec_t<4, wp::int32> var_simplex_index2,
    Polytope_10582b13 & ret_0,
    GJKResult_8184e255 & ret_1)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.25;
    const wp::int32 var_1 = 0;
    wp::vec_t<3, wp::float32> var_2;
    const wp::int32 var_3 = 1;
    wp::vec_t<3, wp::float32> var_4;
    wp::vec_t<3, wp::float32> var_5;
    const wp::int32 var_6 = 2;
    wp::vec_t<3, wp::float32> var_7;
    wp::vec_t<3, wp::float32> var_8;
    const wp::int32 var_9 = 3;
    wp::vec_t<3, wp::float32> var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::vec_t<3, wp::float32> var_12;
    const wp::int32 var_13 = 0;
    wp::vec_t<3, wp::float32> var_14;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_15;
    const wp::int32 var_16 = 0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_17;
    const wp::int32 var_18 = 0;
    wp::vec_t<3, wp::float32> var_19;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_20;
    const wp::int32 var_21 = 1;
    wp::array_t<wp::vec_t<3, wp::float32>> var_22;
    const wp::int32 var_23 = 1;
    wp::vec_t<3, wp::float32> var_24;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_25;
    const wp::int32 var_26 = 2;
    wp::array_t<wp::vec_t<3, wp::float32>> var_27;
    const wp::int32 var_28 = 1;
    wp::vec_t<3, wp::float32> var_29;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_30;
    const wp::int32 var_31 = 3;
    wp::array_t<wp::vec_t<3, wp::float32>> var_32;
    const wp::int32 var_33 = 2;
    wp::vec_t<3, wp::float32> var_34;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_35;
    const wp::int32 var_36 = 4;
    wp::array_t<wp::vec_t<3, wp::float32>> var_37;
    const wp::int32 var_38 = 2;
    wp::vec_t<3, wp::float32> var_39;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_40;
    const wp::int32 var_41 = 5;
    wp::array_t<wp::vec_t<3, wp::float32>> var_42;
    const wp::int32 var_43 = 3;
    wp::vec_t<3, wp::float32> var_44;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_45;
    const wp::int32 var_46 = 6;
    wp::array_t<wp::vec_t<3, wp::float32>> var_47;
    const wp::int32 var_48 = 3;
    wp::vec_t<3, wp::float32> var_49;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_50;
    const wp::int32 var_51 = 7;
    wp::array_t<wp::vec_t<3, wp::float32>> var_52;
    const wp::int32 var_53 = 0;
    wp::int32 var_54;
    wp::array_t<wp::int32>* var_55;
    const wp::int32 var_56 = 0;
    wp::array_t<wp::int32> var_57;
    const wp::int32 var_58 = 0;
    wp::int32 var_59;
    wp::array_t<wp::int32>* var_60;
    const wp::int32 var_61 = 1;
    wp::array_t<wp::int32> var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::array_t<wp::int32>* var_65;
    const wp::int32 var_66 = 2;
    wp::array_t<wp::int32> var_67;
    const wp::int32 var_68 = 1;
    wp::int32 var_69;
    wp::array_t<wp::int32>* var_70;
    const wp::int32 var_71 = 3;
    wp::array_t<wp::int32> var_72;
    const wp::int32 var_73 = 2;
    wp::int32 var_74;
    wp::array_t<wp::int32>* var_75;
    const wp::int32 var_76 = 4;
    wp::array_t<wp::int32> var_77;
    const wp::int32 var_78 = 2;
    wp::int32 var_79;
    wp::array_t<wp::int32>* var_80;
    const wp::int32 var_81 = 5;
    wp::array_t<wp::int32> var_82;
    const wp::int32 var_83 = 3;
    wp::int32 var_84;
    wp::array_t<wp::int32>* var_85;
    const wp::int32 var_86 = 6;
    wp::array_t<wp::int32> var_87;
    const wp::int32 var_88 = 3;
    wp::int32 var_89;
    wp::array_t<wp::int32>* var_90;
    const wp::int32 var_91 = 7;
    wp::array_t<wp::int32> var_92;
    wp::vec_t<4, wp::float32> var_93;
    const wp::int32 var_94 = 0;
    wp::int32 var_95;
    const wp::int32 var_96 = 0;
    const wp::int32 var_97 = 0;
    const wp::int32 var_98 = 1;
    const wp::int32 var_99 = 2;
    wp::float32 var_100;
    const wp::int32 var_101 = 0;
    const wp::int32 var_102 = 0;
    wp::float32 var_103;
    const wp::float32 var_104 = 1e-17;
    bool var_105;
    const wp::int32 var_106 = -1;
    const wp::int32 var_107 = 0;
    const wp::int32 var_108 = 1;
    const wp::int32 var_109 = 2;
    GJKResult_8184e255 var_110;
    const wp::int32 var_111 = 1;
    const wp::int32 var_112 = 0;
    const wp::int32 var_113 = 3;
    const wp::int32 var_114 = 1;
    wp::float32 var_115;
    const wp::int32 var_116 = 1;
    const wp::int32 var_117 = 1;
    wp::float32 var_118;
    bool var_119;
    const wp::int32 var_120 = -1;
    const wp::int32 var_121 = 0;
    const wp::int32 var_122 = 3;
    const wp::int32 var_123 = 1;
    GJKResult_8184e255 var_124;
    const wp::int32 var_125 = 0;
    wp::float32 var_126;
    const wp::int32 var_127 = 1;
    wp::float32 var_128;
    bool var_129;
    const wp::int32 var_130 = 0;
    const wp::int32 var_131 = 1;
    wp::int32 var_132;
    const wp::int32 var_133 = 2;
    const wp::int32 var_134 = 0;
    const wp::int32 var_135 = 2;
    const wp::int32 var_136 = 3;
    wp::float32 var_137;
    const wp::int32 var_138 = 2;
    const wp::int32 var_139 = 2;
    wp::float32 var_140;
    bool var_141;
    const wp::int32 var_142 = -1;
    const wp::int32 var_143 = 0;
    const wp::int32 var_144 = 2;
    const wp::int32 var_145 = 3;
    GJKResult_8184e255 var_146;
    const wp::int32 var_147 = 2;
    wp::float32 var_148;
    wp::float32 var_149;
    bool var_150;
    const wp::int32 var_151 = 2;
    wp::int32 var_152;
    const wp::int32 var_153 = 3;
    const wp::int32 var_154 = 3;
    const wp::int32 var_155 = 2;
    const wp::int32 var_156 = 1;
    wp::float32 var_157;
    const wp::int32 var_158 = 3;
    const wp::int32 var_159 = 3;
    wp::float32 var_160;
    bool var_161;
    const wp::int32 var_162 = -1;
    const wp::int32 var_163 = 3;
    const wp::int32 var_164 = 2;
    const wp::int32 var_165 = 1;
    GJKResult_8184e255 var_166;
    const wp::int32 var_167 = 3;
    wp::float32 var_168;
    wp::float32 var_169;
    bool var_170;
    const wp::int32 var_171 = 3;
    wp::int32 var_172;
    const wp::int32 var_173 = 0;
    wp::vec_t<3, wp::float32> var_174;
    const wp::int32 var_175 = 1;
    wp::vec_t<3, wp::float32> var_176;
    const wp::int32 var_177 = 2;
    wp::vec_t<3, wp::float32> var_178;
    const wp::int32 var_179 = 3;
    wp::vec_t<3, wp::float32> var_180;
    bool var_181;
    bool var_182;
    wp::float32 var_183;
    const wp::float32 var_184 = 1e-15;
    bool var_185;
    const wp::int32 var_186 = 12;
    GJKResult_8184e255 var_187;
    const wp::int32 var_188 = -1;
    const wp::int32 var_189 = 0;
    bool var_190;
    const wp::int32 var_191 = 0;
    const wp::int32 var_192 = 1;
    const wp::int32 var_193 = 2;
    GJKResult_8184e255 var_194;
    const wp::int32 var_195 = 1;
    bool var_196;
    const wp::int32 var_197 = 0;
    const wp::int32 var_198 = 3;
    const wp::int32 var_199 = 1;
    GJKResult_8184e255 var_200;
    const wp::int32 var_201 = 2;
    bool var_202;
    const wp::int32 var_203 = 0;
    const wp::int32 var_204 = 2;
    const wp::int32 var_205 = 3;
    GJKResult_8184e255 var_206;
    const wp::int32 var_207 = 3;
    const wp::int32 var_208 = 2;
    const wp::int32 var_209 = 1;
    GJKResult_8184e255 var_210;
    const wp::int32 var_211 = 4;
    const wp::int32 var_212 = 4;
    const wp::int32 var_213 = 0;
    GJKResult_8184e255 var_214;
    //---------
    // forward
    // def _polytope4(                                                                        <L 1236>
    // pt.center = 0.25 * (simplex[0] + simplex[1] + simplex[2] + simplex[3])                 <L 1247>
    var_2 = wp::extract(var_simplex, var_1);
    var_4 = wp::extract(var_simplex, var_3);
    var_5 = wp::add(var_2, var_4);
    var_7 = wp::extract(var_simplex, var_6);
    var_8 = wp::add(var_5, var_7);
    var_10 = wp::extract(var_simplex, var_9);
    var_11 = wp::add(var_8, var_10);
    var_12 = wp::mul(var_0, var_11);
    var_pt.center = var_12;
    // pt.vert[0] = simplex1[0]                                                               <L 1249>
    var_14 = wp::extract(var_simplex1, var_13);
    var_15 = &((var_pt).vert);
    var_17 = wp::load(var_15);
    wp::array_store(var_17, var_16, var_14);
    // pt.vert[1] = simplex2[0]                                                               <L 1250>
    var_19 = wp::extract(var_simplex2, var_18);
    var_20 = &((var_pt).vert);
    var_22 = wp::load(var_20);
    wp::array_store(var_22, var_21, var_19);
    // pt.vert[2] = simplex1[1]                                                               <L 1251>
    var_24 = wp::extract(var_simplex1, var_23);
    var_25 = &((var_pt).vert);
    var_27 = wp::load(var_25);
    wp::array_store(var_27, var_26, var_24);
    // pt.vert[3] = simplex2[1]                                                               <L 1252>
    var_29 = wp::extract(var_simplex2, var_28);
    var_30 = &((var_pt).vert);
    var_32 = wp::load(var_30);
    wp::array_store(var_32, var_31, var_29);
    // pt.vert[4] = simplex1[2]                                                               <L 1253>
    var_34 = wp::extract(var_simplex1, var_33);
    var_35 = &((var_pt).vert);
    var_37 = wp::load(var_35);
    wp::array_store(var_37, var_36, var_34);
    // pt.vert[5] = simplex2[2]                                                               <L 1254>
    var_39 = wp::extract(var_simplex2, var_38);
    var_40 = &((var_pt).vert);
    var_42 = wp::load(var_40);
    wp::array_store(var_42, var_41, var_39);
    // pt.vert[6] = simplex1[3]                                                               <L 1255>
    var_44 = wp::extract(var_simplex1, var_43);
    var_45 = &((var_pt).vert);
    var_47 = wp::load(var_45);
    wp::array_store(var_47, var_46, var_44);
    // pt.vert[7] = simplex2[3]                                                               <L 1256>
    var_49 = wp::extract(var_simplex2, var_48);
    var_50 = &((var_pt).vert);
    var_52 = wp::load(var_50);
    wp::array_store(var_52, var_51, var_49);
    // pt.vert_index[0] = simplex_index1[0]                                                   <L 1258>
    var_54 = wp::extract(var_simplex_index1, var_53);
    var_55 = &((var_pt).vert_index);
    var_57 = wp::load(var_55);
    wp::array_store(var_57, var_56, var_54);
    // pt.vert_index[1] = simplex_index2[0]                                                   <L 1259>
    var_59 = wp::extract(var_simplex_index2, var_58);
    var_60 = &((var_pt).vert_index);
    var_62 = wp::load(var_60);
    wp::array_store(var_62, var_61, var_59);
    // pt.vert_index[2] = simplex_index1[1]                                                   <L 1260>
    var_64 = wp::extract(var_simplex_index1, var_63);
    var_65 = &((var_pt).vert_index);
    var_67 = wp::load(var_65);
    wp::array_store(var_67, var_66, var_64);
    // pt.vert_index[3] = simplex_index2[1]                                                   <L 1261>
    var_69 = wp::extract(var_simplex_index2, var_68);
    var_70 = &((var_pt).vert_index);
    var_72 = wp::load(var_70);
    wp::array_store(var_72, var_71, var_69);
    // pt.vert_index[4] = simplex_index1[2]                                                   <L 1262>
    var_74 = wp::extract(var_simplex_index1, var_73);
    var_75 = &((var_pt).vert_index);
    var_77 = wp::load(var_75);
    wp::array_store(var_77, var_76, var_74);
    // pt.vert_index[5] = simplex_index2[2]                                                   <L 1263>
    var_79 = wp::extract(var_simplex_index2, var_78);
    var_80 = &((var_pt).vert_index);
    var_82 = wp::load(var_80);
    wp::array_store(var_82, var_81, var_79);
    // pt.vert_index[6] = simplex_index1[3]                                                   <L 1264>
    var_84 = wp::extract(var_simplex_index1, var_83);
    var_85 = &((var_pt).vert_index);
    var_87 = wp::load(var_85);
    wp::array_store(var_87, var_86, var_84);
    // pt.vert_index[7] = simplex_index2[3]                                                   <L 1265>
    var_89 = wp::extract(var_simplex_index2, var_88);
    var_90 = &((var_pt).vert_index);
    var_92 = wp::load(var_90);
    wp::array_store(var_92, var_91, var_89);
    // dist = wp.vec4()                                                                       <L 1267>
    var_93 = wp::vec_t<4, wp::float32>();
    // idx = int(0)                                                                           <L 1268>
    var_95 = wp::int(var_94);
    // dist[0] = _attach_face(pt, 0, 0, 1, 2)                                                 <L 1271>
    var_100 = _attach_face_0(var_pt, var_96, var_97, var_98, var_99);
    wp::assign_inplace(var_93, var_101, var_100);
    // if dist[0] < MIN_DIST4:                                                                <L 1272>
    var_103 = wp::extract(var_93, var_102);
    var_105 = (var_103 < var_104);
    if (var_105) {
        // pt.status = -1                                                                     <L 1273>
        var_pt.status = var_106;
        // return pt, _replace_simplex3(pt, 0, 1, 2)                                          <L 1274>
        var_110 = _replace_simplex3_0(var_pt, var_107, var_108, var_109);
        ret_0 = var_pt;
        ret_1 = var_110;
        return;
    }
    // dist[1] = _attach_face(pt, 1, 0, 3, 1)                                                 <L 1276>
    var_115 = _attach_face_0(var_pt, var_111, var_112, var_113, var_114);
    wp::assign_inplace(var_93, var_116, var_115);
    // if dist[1] < MIN_DIST4:                                                                <L 1277>
    var_118 = wp::extract(var_93, var_117);
    var_119 = (var_118 < var_104);
    if (var_119) {
        // pt.status = -1                                                                     <L 1278>
        var_pt.status = var_120;
        // return pt, _replace_simplex3(pt, 0, 3, 1)                                          <L 1279>
        var_124 = _replace_simplex3_0(var_pt, var_121, var_122, var_123);
        ret_0 = var_pt;
        ret_1 = var_124;
        return;
    }
    // idx = wp.where(dist[0] < dist[1], 0, 1)                                                <L 1280>
    var_126 = wp::extract(var_93, var_125);
    var_128 = wp::extract(var_93, var_127);
    var_129 = (var_126 < var_128);
    var_132 = wp::where(var_129, var_130, var_131);
    // dist[2] = _attach_face(pt, 2, 0, 2, 3)                                                 <L 1282>
    var_137 = _attach_face_0(var_pt, var_133, var_134, var_135, var_136);
    wp::assign_inplace(var_93, var_138, var_137);
    // if dist[2] < MIN_DIST4:                                                                <L 1283>
    var_140 = wp::extract(var_93, var_139);
    var_141 = (var_140 < var_104);
    if (var_141) {
        // pt.status = -1                                                                     <L 1284>
        var_pt.status = var_142;
        // return pt, _replace_simplex3(pt, 0, 2, 3)                                          <L 1285>
        var_146 = _replace_simplex3_0(var_pt, var_143, var_144, var_145);
        ret_0 = var_pt;
        ret_1 = var_146;
        return;
    }
    // idx = wp.where(dist[2] < dist[idx], 2, idx)                                            <L 1286>
    var_148 = wp::extract(var_93, var_147);
    var_149 = wp::extract(var_93, var_132);
    var_150 = (var_148 < var_149);
    var_152 = wp::where(var_150, var_151, var_132);
    // dist[3] = _attach_face(pt, 3, 3, 2, 1)                                                 <L 1288>
    var_157 = _attach_face_0(var_pt, var_153, var_154, var_155, var_156);
    wp::assign_inplace(var_93, var_158, var_157);
    // if dist[3] < MIN_DIST4:                                                                <L 1289>
    var_160 = wp::extract(var_93, var_159);
    var_161 = (var_160 < var_104);
    if (var_161) {
        // pt.status = -1                                                                     <L 1290>
        var_pt.status = var_162;
        // return pt, _replace_simplex3(pt, 3, 2, 1)                                          <L 1291>
        var_166 = _replace_simplex3_0(var_pt, var_163, var_164, var_165);
        ret_0 = var_pt;
        ret_1 = var_166;
        return;
    }
    // idx = wp.where(dist[3] < dist[idx], 3, idx)                                            <L 1292>
    var_168 = wp::extract(var_93, var_167);
    var_169 = wp::extract(var_93, var_152);
    var_170 = (var_168 < var_169);
    var_172 = wp::where(var_170, var_171, var_152);
    // if not _test_tetra(simplex[0], simplex[1], simplex[2], simplex[3]):                    <L 1294>
    var_174 = wp::extract(var_simplex, var_173);
    var_176 = wp::extract(var_simplex, var_175);
    var_178 = wp::extract(var_simplex, var_177);
    var_180 = wp::extract(var_simplex, var_179);
    var_181 = _test_tetra_0(var_174, var_176, var_178, var_180);
    var_182 = wp::unot(var_181);
    if (var_182) {
        // if dist[idx] > MINVAL:                                                             <L 1295>
        var_183 = wp::extract(var_93, var_172);
        var_185 = (var_183 > var_184);
        if (var_185) {
            // pt.status = 12                                                                 <L 1296>
            var_pt.status = var_186;
            // return pt, GJKResult()                                                         <L 1297>
            var_187 = GJKResult_8184e255();
            ret_0 = var_pt;
            ret_1 = var_187;
            return;
        }
        // pt.status = -1                                                                     <L 1300>
        var_pt.status = var_188;
        // if idx == 0:                                                                       <L 1301>
        var_190 = (var_172 == var_189);
        if (var_190) {
            // return pt, _replace_simplex3(pt, 0, 1, 2)                                      <L 1302>
            var_194 = _replace_simplex3_0(var_pt, var_191, var_192, var_193);
            ret_0 = var_pt;
            ret_1 = var_194;
            return;
        }
        else {
            // elif idx == 1:                                                                 <L 1303>
            var_196 = (var_172 == var_195);
            if (var_196) {
                // return pt, _replace_simplex3(pt, 0, 3, 1)                                  <L 1304>
                var_200 = _replace_simplex3_0(var_pt, var_197, var_198, var_199);
                ret_0 = var_pt;
                ret_1 = var_200;
                return;
            }
            else {
                // elif idx == 2:                                                             <L 1305>
                var_202 = (var_172 == var_201);
                if (var_202) {
                    // return pt, _replace_simplex3(pt, 0, 2, 3)                              <L 1306>
                    var_206 = _replace_simplex3_0(var_pt, var_203, var_204, var_205);
                    ret_0 = var_pt;
                    ret_1 = var_206;
                    return;
                }
                else {
                    // return pt, _replace_simplex3(pt, 3, 2, 1)                              <L 1308>
                    var_210 = _replace_simplex3_0(var_pt, var_207, var_208, var_209);
                    ret_0 = var_pt;
                    ret_1 = var_210;
                    return;
                }
            }
        }
    }
    // pt.nvert = 4                                                                           <L 1311>
    var_pt.nvert = var_211;
    // pt.nface = 4                                                                           <L 1312>
    var_pt.nface = var_212;
    // pt.status = 0                                                                          <L 1313>
    var_pt.status = var_213;
    // return pt, GJKResult()                                                                 <L 1314>
    var_214 = GJKResult_8184e255();
    ret_0 = var_pt;
    ret_1 = var_214;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:857
static bool _tri_point_intersect_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> var_p)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 1;
    wp::float32 var_4;
    const wp::int32 var_5 = 2;
    wp::float32 var_6;
    bool var_7;
    const wp::float32 var_8 = 0.0;
    bool var_9;
    const wp::float32 var_10 = 0.0;
    bool var_11;
    const wp::float32 var_12 = 0.0;
    bool var_13;
    const bool var_14 = false;
    wp::vec_t<3, wp::float32> var_15;
    const wp::int32 var_16 = 0;
    wp::float32 var_17;
    wp::float32 var_18;
    const wp::int32 var_19 = 0;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 0;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 0;
    const wp::int32 var_28 = 1;
    wp::float32 var_29;
    wp::float32 var_30;
    const wp::int32 var_31 = 1;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    const wp::int32 var_35 = 1;
    wp::float32 var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 1;
    const wp::int32 var_40 = 2;
    wp::float32 var_41;
    wp::float32 var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    wp::float32 var_45;
    wp::float32 var_46;
    const wp::int32 var_47 = 2;
    wp::float32 var_48;
    wp::float32 var_49;
    wp::float32 var_50;
    const wp::int32 var_51 = 2;
    wp::vec_t<3, wp::float32> var_52;
    wp::float32 var_53;
    const wp::float32 var_54 = 1e-15;
    bool var_55;
    //---------
    // forward
    // def _tri_point_intersect(v1: wp.vec3, v2: wp.vec3, v3: wp.vec3, p: wp.vec3) -> bool:       <L 858>
    // coordinates = _tri_affine_coord(v1, v2, v3, p)                                         <L 859>
    var_0 = _tri_affine_coord_0(var_v1, var_v2, var_v3, var_p);
    // l1 = coordinates[0]                                                                    <L 860>
    var_2 = wp::extract(var_0, var_1);
    // l2 = coordinates[1]                                                                    <L 861>
    var_4 = wp::extract(var_0, var_3);
    // l3 = coordinates[2]                                                                    <L 862>
    var_6 = wp::extract(var_0, var_5);
    // if l1 < 0.0 or l2 < 0.0 or l3 < 0.0:                                                   <L 864>
    var_9 = (var_2 < var_8);
    var_7 = var_9;
    if (!var_7) {
        var_11 = (var_4 < var_10);
        var_7 = var_7 || var_11;
    }
    if (!var_7) {
        var_13 = (var_6 < var_12);
        var_7 = var_7 || var_13;
    }
    if (var_7) {
        // return False                                                                       <L 865>
        return var_14;
    }
    // pr = wp.vec3()                                                                         <L 867>
    var_15 = wp::vec_t<3, wp::float32>();
    // pr[0] = v1[0] * l1 + v2[0] * l2 + v3[0] * l3                                           <L 868>
    var_17 = wp::extract(var_v1, var_16);
    var_18 = wp::mul(var_17, var_2);
    var_20 = wp::extract(var_v2, var_19);
    var_21 = wp::mul(var_20, var_4);
    var_22 = wp::add(var_18, var_21);
    var_24 = wp::extract(var_v3, var_23);
    var_25 = wp::mul(var_24, var_6);
    var_26 = wp::add(var_22, var_25);
    wp::assign_inplace(var_15, var_27, var_26);
    // pr[1] = v1[1] * l1 + v2[1] * l2 + v3[1] * l3                                           <L 869>
    var_29 = wp::extract(var_v1, var_28);
    var_30 = wp::mul(var_29, var_2);
    var_32 = wp::extract(var_v2, var_31);
    var_33 = wp::mul(var_32, var_4);
    var_34 = wp::add(var_30, var_33);
    var_36 = wp::extract(var_v3, var_35);
    var_37 = wp::mul(var_36, var_6);
    var_38 = wp::add(var_34, var_37);
    wp::assign_inplace(var_15, var_39, var_38);
    // pr[2] = v1[2] * l1 + v2[2] * l2 + v3[2] * l3                                           <L 870>
    var_41 = wp::extract(var_v1, var_40);
    var_42 = wp::mul(var_41, var_2);
    var_44 = wp::extract(var_v2, var_43);
    var_45 = wp::mul(var_44, var_4);
    var_46 = wp::add(var_42, var_45);
    var_48 = wp::extract(var_v3, var_47);
    var_49 = wp::mul(var_48, var_6);
    var_50 = wp::add(var_46, var_49);
    wp::assign_inplace(var_15, var_51, var_50);
    // return wp.norm_l2(pr - p) < MINVAL                                                     <L 871>
    var_52 = wp::sub(var_15, var_p);
    var_53 = norm_l2_0(var_52);
    var_55 = (var_53 < var_54);
    return var_55;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1142
static Polytope_10582b13 _polytope3_0(
    Polytope_10582b13 var_pt,
    wp::float32 var_dist,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::mat_t<4, 3, wp::float32> var_simplex1,
    wp::mat_t<4, 3, wp::float32> var_simplex2,
    wp::vec_t<4, wp::int32> var_simplex_index1,
    wp::vec_t<4, wp::int32> var_simplex_index2,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::vec_t<3, wp::float32> var_1;
    const wp::int32 var_2 = 1;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    const wp::int32 var_5 = 2;
    wp::vec_t<3, wp::float32> var_6;
    wp::vec_t<3, wp::float32> var_7;
    const wp::float32 var_8 = 0.3333333333333333;
    wp::vec_t<3, wp::float32> var_9;
    const wp::int32 var_10 = 1;
    wp::vec_t<3, wp::float32> var_11;
    const wp::int32 var_12 = 0;
    wp::vec_t<3, wp::float32> var_13;
    wp::vec_t<3, wp::float32> var_14;
    const wp::int32 var_15 = 2;
    wp::vec_t<3, wp::float32> var_16;
    const wp::int32 var_17 = 0;
    wp::vec_t<3, wp::float32> var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::vec_t<3, wp::float32> var_20;
    wp::float32 var_21;
    const wp::float32 var_22 = 1e-15;
    bool var_23;
    const wp::int32 var_24 = 2;
    wp::vec_t<3, wp::float32> var_25;
    const wp::int32 var_26 = 0;
    wp::vec_t<3, wp::float32> var_27;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_28;
    const wp::int32 var_29 = 0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_30;
    const wp::int32 var_31 = 0;
    wp::vec_t<3, wp::float32> var_32;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_33;
    const wp::int32 var_34 = 1;
    wp::array_t<wp::vec_t<3, wp::float32>> var_35;
    const wp::int32 var_36 = 1;
    wp::vec_t<3, wp::float32> var_37;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_38;
    const wp::int32 var_39 = 2;
    wp::array_t<wp::vec_t<3, wp::float32>> var_40;
    const wp::int32 var_41 = 1;
    wp::vec_t<3, wp::float32> var_42;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_43;
    const wp::int32 var_44 = 3;
    wp::array_t<wp::vec_t<3, wp::float32>> var_45;
    const wp::int32 var_46 = 2;
    wp::vec_t<3, wp::float32> var_47;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_48;
    const wp::int32 var_49 = 4;
    wp::array_t<wp::vec_t<3, wp::float32>> var_50;
    const wp::int32 var_51 = 2;
    wp::vec_t<3, wp::float32> var_52;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_53;
    const wp::int32 var_54 = 5;
    wp::array_t<wp::vec_t<3, wp::float32>> var_55;
    const wp::int32 var_56 = 0;
    wp::int32 var_57;
    wp::array_t<wp::int32>* var_58;
    const wp::int32 var_59 = 0;
    wp::array_t<wp::int32> var_60;
    const wp::int32 var_61 = 0;
    wp::int32 var_62;
    wp::array_t<wp::int32>* var_63;
    const wp::int32 var_64 = 1;
    wp::array_t<wp::int32> var_65;
    const wp::int32 var_66 = 1;
    wp::int32 var_67;
    wp::array_t<wp::int32>* var_68;
    const wp::int32 var_69 = 2;
    wp::array_t<wp::int32> var_70;
    const wp::int32 var_71 = 1;
    wp::int32 var_72;
    wp::array_t<wp::int32>* var_73;
    const wp::int32 var_74 = 3;
    wp::array_t<wp::int32> var_75;
    const wp::int32 var_76 = 2;
    wp::int32 var_77;
    wp::array_t<wp::int32>* var_78;
    const wp::int32 var_79 = 4;
    wp::array_t<wp::int32> var_80;
    const wp::int32 var_81 = 2;
    wp::int32 var_82;
    wp::array_t<wp::int32>* var_83;
    const wp::int32 var_84 = 5;
    wp::array_t<wp::int32> var_85;
    const wp::int32 var_86 = 3;
    wp::vec_t<3, wp::float32> var_87;
    wp::int32 var_88;
    wp::int32 var_89;
    const wp::int32 var_90 = 4;
    wp::int32 var_91;
    wp::int32 var_92;
    const wp::int32 var_93 = 0;
    wp::vec_t<3, wp::float32> var_94;
    const wp::int32 var_95 = 1;
    wp::vec_t<3, wp::float32> var_96;
    const wp::int32 var_97 = 2;
    wp::vec_t<3, wp::float32> var_98;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_99;
    const wp::int32 var_100 = 6;
    wp::array_t<wp::vec_t<3, wp::float32>> var_101;
    wp::vec_t<3, wp::float32>* var_102;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_103;
    const wp::int32 var_104 = 7;
    wp::array_t<wp::vec_t<3, wp::float32>> var_105;
    wp::vec_t<3, wp::float32>* var_106;
    wp::vec_t<3, wp::float32> var_107;
    const wp::int32 var_108 = 1;
    wp::vec_t<3, wp::float32> var_109;
    const wp::int32 var_110 = 1;
    wp::vec_t<3, wp::float32> var_111;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_112;
    const wp::int32 var_113 = 8;
    wp::array_t<wp::vec_t<3, wp::float32>> var_114;
    wp::vec_t<3, wp::float32>* var_115;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_116;
    const wp::int32 var_117 = 9;
    wp::array_t<wp::vec_t<3, wp::float32>> var_118;
    wp::vec_t<3, wp::float32>* var_119;
    wp::vec_t<3, wp::float32> var_120;
    const wp::int32 var_121 = 1;
    wp::vec_t<3, wp::float32> var_122;
    const wp::int32 var_123 = 1;
    wp::vec_t<3, wp::float32> var_124;
    bool var_125;
    const wp::int32 var_126 = 3;
    bool var_127;
    const wp::int32 var_128 = 4;
    bool var_129;
    const wp::float32 var_130 = 1e-05;
    bool var_131;
    bool var_132;
    bool var_133;
    bool var_134;
    bool var_135;
    const wp::int32 var_136 = 5;
    const wp::int32 var_137 = 0;
    const wp::int32 var_138 = 4;
    const wp::int32 var_139 = 0;
    const wp::int32 var_140 = 1;
    wp::float32 var_141;
    const wp::float32 var_142 = 1e-10;
    bool var_143;
    const wp::int32 var_144 = 6;
    const wp::int32 var_145 = 1;
    const wp::int32 var_146 = 4;
    const wp::int32 var_147 = 2;
    const wp::int32 var_148 = 0;
    wp::float32 var_149;
    bool var_150;
    const wp::int32 var_151 = 7;
    const wp::int32 var_152 = 2;
    const wp::int32 var_153 = 4;
    const wp::int32 var_154 = 1;
    const wp::int32 var_155 = 2;
    wp::float32 var_156;
    bool var_157;
    const wp::int32 var_158 = 8;
    const wp::int32 var_159 = 3;
    const wp::int32 var_160 = 3;
    const wp::int32 var_161 = 1;
    const wp::int32 var_162 = 0;
    wp::float32 var_163;
    bool var_164;
    const wp::int32 var_165 = 9;
    const wp::int32 var_166 = 4;
    const wp::int32 var_167 = 3;
    const wp::int32 var_168 = 0;
    const wp::int32 var_169 = 2;
    wp::float32 var_170;
    bool var_171;
    const wp::int32 var_172 = 10;
    const wp::int32 var_173 = 5;
    const wp::int32 var_174 = 3;
    const wp::int32 var_175 = 2;
    const wp::int32 var_176 = 1;
    wp::float32 var_177;
    bool var_178;
    const wp::int32 var_179 = 11;
    const wp::int32 var_180 = 5;
    const wp::int32 var_181 = 6;
    const wp::int32 var_182 = 0;
    //---------
    // forward
    // def _polytope3(                                                                        <L 1143>
    // pt.center = (simplex[0] + simplex[1] + simplex[2]) * wp.static(1.0 / 3.0)              <L 1159>
    var_1 = wp::extract(var_simplex, var_0);
    var_3 = wp::extract(var_simplex, var_2);
    var_4 = wp::add(var_1, var_3);
    var_6 = wp::extract(var_simplex, var_5);
    var_7 = wp::add(var_4, var_6);
    var_9 = wp::mul(var_7, var_8);
    var_pt.center = var_9;
    // n = wp.cross(simplex[1] - simplex[0], simplex[2] - simplex[0])                         <L 1162>
    var_11 = wp::extract(var_simplex, var_10);
    var_13 = wp::extract(var_simplex, var_12);
    var_14 = wp::sub(var_11, var_13);
    var_16 = wp::extract(var_simplex, var_15);
    var_18 = wp::extract(var_simplex, var_17);
    var_19 = wp::sub(var_16, var_18);
    var_20 = wp::cross(var_14, var_19);
    // norm = wp.norm_l2(n)                                                                   <L 1163>
    var_21 = norm_l2_0(var_20);
    // if norm < MINVAL:                                                                      <L 1164>
    var_23 = (var_21 < var_22);
    if (var_23) {
        // pt.status = 2                                                                      <L 1165>
        var_pt.status = var_24;
        // return pt                                                                          <L 1166>
        return var_pt;
    }
    // n = n / norm                                                                           <L 1167>
    var_25 = wp::div(var_20, var_21);
    // pt.vert[0] = simplex1[0]                                                               <L 1169>
    var_27 = wp::extract(var_simplex1, var_26);
    var_28 = &((var_pt).vert);
    var_30 = wp::load(var_28);
    wp::array_store(var_30, var_29, var_27);
    // pt.vert[1] = simplex2[0]                                                               <L 1170>
    var_32 = wp::extract(var_simplex2, var_31);
    var_33 = &((var_pt).vert);
    var_35 = wp::load(var_33);
    wp::array_store(var_35, var_34, var_32);
    // pt.vert[2] = simplex1[1]                                                               <L 1171>
    var_37 = wp::extract(var_simplex1, var_36);
    var_38 = &((var_pt).vert);
    var_40 = wp::load(var_38);
    wp::array_store(var_40, var_39, var_37);
    // pt.vert[3] = simplex2[1]                                                               <L 1172>
    var_42 = wp::extract(var_simplex2, var_41);
    var_43 = &((var_pt).vert);
    var_45 = wp::load(var_43);
    wp::array_store(var_45, var_44, var_42);
    // pt.vert[4] = simplex1[2]                                                               <L 1173>
    var_47 = wp::extract(var_simplex1, var_46);
    var_48 = &((var_pt).vert);
    var_50 = wp::load(var_48);
    wp::array_store(var_50, var_49, var_47);
    // pt.vert[5] = simplex2[2]                                                               <L 1174>
    var_52 = wp::extract(var_simplex2, var_51);
    var_53 = &((var_pt).vert);
    var_55 = wp::load(var_53);
    wp::array_store(var_55, var_54, var_52);
    // pt.vert_index[0] = simplex_index1[0]                                                   <L 1176>
    var_57 = wp::extract(var_simplex_index1, var_56);
    var_58 = &((var_pt).vert_index);
    var_60 = wp::load(var_58);
    wp::array_store(var_60, var_59, var_57);
    // pt.vert_index[1] = simplex_index2[0]                                                   <L 1177>
    var_62 = wp::extract(var_simplex_index2, var_61);
    var_63 = &((var_pt).vert_index);
    var_65 = wp::load(var_63);
    wp::array_store(var_65, var_64, var_62);
    // pt.vert_index[2] = simplex_index1[1]                                                   <L 1178>
    var_67 = wp::extract(var_simplex_index1, var_66);
    var_68 = &((var_pt).vert_index);
    var_70 = wp::load(var_68);
    wp::array_store(var_70, var_69, var_67);
    // pt.vert_index[3] = simplex_index2[1]                                                   <L 1179>
    var_72 = wp::extract(var_simplex_index2, var_71);
    var_73 = &((var_pt).vert_index);
    var_75 = wp::load(var_73);
    wp::array_store(var_75, var_74, var_72);
    // pt.vert_index[4] = simplex_index1[2]                                                   <L 1180>
    var_77 = wp::extract(var_simplex_index1, var_76);
    var_78 = &((var_pt).vert_index);
    var_80 = wp::load(var_78);
    wp::array_store(var_80, var_79, var_77);
    // pt.vert_index[5] = simplex_index2[2]                                                   <L 1181>
    var_82 = wp::extract(var_simplex_index2, var_81);
    var_83 = &((var_pt).vert_index);
    var_85 = wp::load(var_83);
    wp::array_store(var_85, var_84, var_82);
    // _epa_support(pt, 3, geom1, geom2, geomtype1, geomtype2, -n)                            <L 1183>
    var_87 = wp::neg(var_25);
    _epa_support_0(var_pt, var_86, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_87, var_88, var_89);
    // _epa_support(pt, 4, geom1, geom2, geomtype1, geomtype2, n)                             <L 1184>
    _epa_support_0(var_pt, var_90, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_25, var_91, var_92);
    // v1 = simplex[0]                                                                        <L 1186>
    var_94 = wp::extract(var_simplex, var_93);
    // v2 = simplex[1]                                                                        <L 1187>
    var_96 = wp::extract(var_simplex, var_95);
    // v3 = simplex[2]                                                                        <L 1188>
    var_98 = wp::extract(var_simplex, var_97);
    // v4 = pt.vert[6] - pt.vert[7]                                                           <L 1189>
    var_99 = &((var_pt).vert);
    var_101 = wp::load(var_99);
    var_102 = wp::address(var_101, var_100);
    var_103 = &((var_pt).vert);
    var_105 = wp::load(var_103);
    var_106 = wp::address(var_105, var_104);
    var_109 = wp::load(var_102, var_101, var_108);
    var_111 = wp::load(var_106, var_105, var_110);
    var_107 = wp::sub(var_109, var_111);
    // v5 = pt.vert[8] - pt.vert[9]                                                           <L 1190>
    var_112 = &((var_pt).vert);
    var_114 = wp::load(var_112);
    var_115 = wp::address(var_114, var_113);
    var_116 = &((var_pt).vert);
    var_118 = wp::load(var_116);
    var_119 = wp::address(var_118, var_117);
    var_122 = wp::load(var_115, var_114, var_121);
    var_124 = wp::load(var_119, var_118, var_123);
    var_120 = wp::sub(var_122, var_124);
    // if _tri_point_intersect(v1, v2, v3, v4):                                               <L 1193>
    var_125 = _tri_point_intersect_0(var_94, var_96, var_98, var_107);
    if (var_125) {
        // pt.status = 3                                                                      <L 1194>
        var_pt.status = var_126;
        // return pt                                                                          <L 1195>
        return var_pt;
    }
    // if _tri_point_intersect(v1, v2, v3, v5):                                               <L 1198>
    var_127 = _tri_point_intersect_0(var_94, var_96, var_98, var_120);
    if (var_127) {
        // pt.status = 4                                                                      <L 1199>
        var_pt.status = var_128;
        // return pt                                                                          <L 1200>
        return var_pt;
    }
    // if dist > 1e-5 and not _test_tetra(v1, v2, v3, v4) and not _test_tetra(v1, v2, v3, v5):       <L 1204>
    var_131 = (var_dist > var_130);
    var_129 = var_131;
    if (var_129) {
        var_132 = _test_tetra_0(var_94, var_96, var_98, var_107);
        var_133 = wp::unot(var_132);
        var_129 = var_129 && var_133;
    }
    if (var_129) {
        var_134 = _test_tetra_0(var_94, var_96, var_98, var_120);
        var_135 = wp::unot(var_134);
        var_129 = var_129 && var_135;
    }
    if (var_129) {
        // pt.status = 5                                                                      <L 1205>
        var_pt.status = var_136;
        // return pt                                                                          <L 1206>
        return var_pt;
    }
    // if _attach_face(pt, 0, 4, 0, 1) < MIN_DIST3:                                           <L 1209>
    var_141 = _attach_face_0(var_pt, var_137, var_138, var_139, var_140);
    var_143 = (var_141 < var_142);
    if (var_143) {
        // pt.status = 6                                                                      <L 1210>
        var_pt.status = var_144;
        // return pt                                                                          <L 1211>
        return var_pt;
    }
    // if _attach_face(pt, 1, 4, 2, 0) < MIN_DIST3:                                           <L 1212>
    var_149 = _attach_face_0(var_pt, var_145, var_146, var_147, var_148);
    var_150 = (var_149 < var_142);
    if (var_150) {
        // pt.status = 7                                                                      <L 1213>
        var_pt.status = var_151;
        // return pt                                                                          <L 1214>
        return var_pt;
    }
    // if _attach_face(pt, 2, 4, 1, 2) < MIN_DIST3:                                           <L 1215>
    var_156 = _attach_face_0(var_pt, var_152, var_153, var_154, var_155);
    var_157 = (var_156 < var_142);
    if (var_157) {
        // pt.status = 8                                                                      <L 1216>
        var_pt.status = var_158;
        // return pt                                                                          <L 1217>
        return var_pt;
    }
    // if _attach_face(pt, 3, 3, 1, 0) < MIN_DIST3:                                           <L 1218>
    var_163 = _attach_face_0(var_pt, var_159, var_160, var_161, var_162);
    var_164 = (var_163 < var_142);
    if (var_164) {
        // pt.status = 9                                                                      <L 1219>
        var_pt.status = var_165;
        // return pt                                                                          <L 1220>
        return var_pt;
    }
    // if _attach_face(pt, 4, 3, 0, 2) < MIN_DIST3:                                           <L 1221>
    var_170 = _attach_face_0(var_pt, var_166, var_167, var_168, var_169);
    var_171 = (var_170 < var_142);
    if (var_171) {
        // pt.status = 10                                                                     <L 1222>
        var_pt.status = var_172;
        // return pt                                                                          <L 1223>
        return var_pt;
    }
    // if _attach_face(pt, 5, 3, 2, 1) < MIN_DIST3:                                           <L 1224>
    var_177 = _attach_face_0(var_pt, var_173, var_174, var_175, var_176);
    var_178 = (var_177 < var_142);
    if (var_178) {
        // pt.status = 11                                                                     <L 1225>
        var_pt.status = var_179;
        // return pt                                                                          <L 1226>
        return var_pt;
    }
    // pt.nvert = 5                                                                           <L 1229>
    var_pt.nvert = var_180;
    // pt.nface = 6                                                                           <L 1230>
    var_pt.nface = var_181;
    // pt.status = 0                                                                          <L 1231>
    var_pt.status = var_182;
    // return pt                                                                              <L 1232>
    return var_pt;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1341
static bool _is_invalid_face_0(
    wp::int32 var_face)
{
    //---------
    // primal vars
    wp::uint32 var_0;
    const wp::uint32 var_1 = 3221225472u;
    wp::uint32 var_2;
    bool var_3;
    //---------
    // forward
    // def _is_invalid_face(face: int) -> bool:                                               <L 1342>
    // return bool(wp.uint32(face) & _FACE_INVALID_OR_DELETED_MASK)                           <L 1344>
    var_0 = wp::uint32(var_face);
    var_2 = wp::bit_and(var_0, var_1);
    var_3 = bool(var_2);
    return var_3;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1323
static wp::int32 _delete_face_0(
    wp::int32 var_face)
{
    //---------
    // primal vars
    wp::uint32 var_0;
    const wp::uint32 var_1 = 2147483648u;
    wp::uint32 var_2;
    wp::int32 var_3;
    //---------
    // forward
    // def _delete_face(face: int) -> int:                                                    <L 1324>
    // return int(wp.uint32(face) | _FACE_DELETED_BIT)                                        <L 1326>
    var_0 = wp::uint32(var_face);
    var_2 = wp::bit_or(var_0, var_1);
    var_3 = wp::int(var_2);
    return var_3;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1317
static wp::vec_t<3, wp::int32> _get_face_verts_0(
    wp::int32 var_face)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1023;
    wp::int32 var_1;
    const wp::int32 var_2 = 10;
    wp::int32 var_3;
    const wp::int32 var_4 = 1023;
    wp::int32 var_5;
    const wp::int32 var_6 = 20;
    wp::int32 var_7;
    const wp::int32 var_8 = 1023;
    wp::int32 var_9;
    wp::vec_t<3, wp::int32> var_10;
    //---------
    // forward
    // def _get_face_verts(face: int) -> wp.vec3i:                                            <L 1318>
    // return wp.vec3i(face & 0x3FF, (face >> 10) & 0x3FF, (face >> 20) & 0x3FF)              <L 1320>
    var_1 = wp::bit_and(var_face, var_0);
    var_3 = wp::rshift(var_face, var_2);
    var_5 = wp::bit_and(var_3, var_4);
    var_7 = wp::rshift(var_face, var_6);
    var_9 = wp::bit_and(var_7, var_8);
    var_10 = wp::vec_t<3, wp::int32>(var_1, var_5, var_9);
    return var_10;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:953
static wp::int32 _add_edge_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_e1,
    wp::int32 var_e2)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    const wp::int32 var_3 = 0;
    bool var_4;
    const wp::int32 var_5 = -1;
    wp::int32 var_6;
    const wp::int32 var_7 = 10;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::range_t var_11;
    wp::int32 var_12;
    wp::array_t<wp::int32>* var_13;
    wp::array_t<wp::int32> var_14;
    wp::int32* var_15;
    bool var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::array_t<wp::int32>* var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    wp::array_t<wp::int32> var_22;
    wp::int32* var_23;
    wp::int32 var_24;
    const wp::int32 var_25 = 1;
    wp::int32 var_26;
    wp::array_t<wp::int32>* var_27;
    wp::array_t<wp::int32> var_28;
    const wp::int32 var_29 = 1;
    wp::int32 var_30;
    wp::array_t<wp::int32>* var_31;
    wp::shape_t* var_32;
    const wp::int32 var_33 = 0;
    wp::int32 var_34;
    wp::shape_t var_35;
    bool var_36;
    const wp::int32 var_37 = -1;
    wp::array_t<wp::int32>* var_38;
    wp::array_t<wp::int32> var_39;
    const wp::int32 var_40 = 1;
    wp::int32 var_41;
    //---------
    // forward
    // def _add_edge(pt: Polytope, e1: int, e2: int) -> int:                                  <L 954>
    // n = pt.nhorizon                                                                        <L 955>
    var_0 = &((var_pt).nhorizon);
    var_2 = wp::load(var_0);
    var_1 = wp::copy(var_2);
    // if n < 0:                                                                              <L 957>
    var_4 = (var_1 < var_3);
    if (var_4) {
        // return -1                                                                          <L 958>
        return var_5;
    }
    // edge = (wp.min(e1, e2) << 10) | wp.max(e1, e2)                                         <L 960>
    var_6 = wp::min(var_e1, var_e2);
    var_8 = wp::lshift(var_6, var_7);
    var_9 = wp::max(var_e1, var_e2);
    var_10 = wp::bit_or(var_8, var_9);
    // for i in range(n):                                                                     <L 962>
    var_11 = wp::range(var_1);
    start_for_1:;
        if (iter_cmp(var_11) == 0) goto end_for_1;
        var_12 = wp::iter_next(var_11);
        // if edge == pt.horizon[i]:                                                          <L 963>
        var_13 = &((var_pt).horizon);
        var_14 = wp::load(var_13);
        var_15 = wp::address(var_14, var_12);
        var_18 = wp::load(var_15, var_14, var_17);
        var_16 = (var_10 == var_18);
        if (var_16) {
            // pt.horizon[i] = pt.horizon[n - 1]                                              <L 964>
            var_19 = &((var_pt).horizon);
            var_21 = wp::sub(var_1, var_20);
            var_22 = wp::load(var_19);
            var_23 = wp::address(var_22, var_21);
            var_26 = wp::load(var_23, var_22, var_25);
            var_24 = wp::copy(var_26);
            var_27 = &((var_pt).horizon);
            var_28 = wp::load(var_27);
            wp::array_store(var_28, var_12, var_24);
            // return n - 1                                                                   <L 965>
            var_30 = wp::sub(var_1, var_29);
            return var_30;
        }
        goto start_for_1;
    end_for_1:;
    // if n == pt.horizon.shape[0]:                                                           <L 968>
    var_31 = &((var_pt).horizon);
    var_32 = &(var_31->shape);
    var_35 = wp::load(var_32);
    var_34 = wp::extract(var_35, var_33);
    var_36 = (var_1 == var_34);
    if (var_36) {
        // return -1                                                                          <L 969>
        return var_37;
    }
    // pt.horizon[n] = edge                                                                   <L 971>
    var_38 = &((var_pt).horizon);
    var_39 = wp::load(var_38);
    wp::array_store(var_39, var_1, var_10);
    // return n + 1                                                                           <L 972>
    var_41 = wp::add(var_1, var_40);
    return var_41;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1329
static bool _is_face_deleted_0(
    wp::int32 var_face)
{
    //---------
    // primal vars
    wp::uint32 var_0;
    const wp::uint32 var_1 = 2147483648u;
    wp::uint32 var_2;
    bool var_3;
    //---------
    // forward
    // def _is_face_deleted(face: int) -> bool:                                               <L 1330>
    // return bool(wp.uint32(face) & _FACE_DELETED_BIT)                                       <L 1332>
    var_0 = wp::uint32(var_face);
    var_2 = wp::bit_and(var_0, var_1);
    var_3 = bool(var_2);
    return var_3;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:948
static wp::vec_t<2, wp::int32> _get_edge_0(
    wp::int32 var_edge)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1023;
    wp::int32 var_1;
    const wp::int32 var_2 = 10;
    wp::int32 var_3;
    const wp::int32 var_4 = 1023;
    wp::int32 var_5;
    wp::vec_t<2, wp::int32> var_6;
    //---------
    // forward
    // def _get_edge(edge: int) -> wp.vec2i:                                                  <L 949>
    // return wp.vec2i(edge & 0x3FF, (edge >> 10) & 0x3FF)                                    <L 950>
    var_1 = wp::bit_and(var_edge, var_0);
    var_3 = wp::rshift(var_edge, var_2);
    var_5 = wp::bit_and(var_3, var_4);
    var_6 = wp::vec_t<2, wp::int32>(var_1, var_5);
    return var_6;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1335
static wp::int32 _invalidate_face_0(
    wp::int32 var_face)
{
    //---------
    // primal vars
    wp::uint32 var_0;
    const wp::uint32 var_1 = 1073741824u;
    wp::uint32 var_2;
    wp::int32 var_3;
    //---------
    // forward
    // def _invalidate_face(face: int) -> int:                                                <L 1336>
    // return int(wp.uint32(face) | _FACE_INVALID_BIT)                                        <L 1338>
    var_0 = wp::uint32(var_face);
    var_2 = wp::bit_or(var_0, var_1);
    var_3 = wp::int(var_2);
    return var_3;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:975
static void _epa_witness_0(
    Polytope_10582b13 var_pt,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::int32 var_face_idx,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::float32 & ret_2)
{
    //---------
    // primal vars
    wp::array_t<wp::int32>* var_0;
    wp::array_t<wp::int32> var_1;
    wp::int32* var_2;
    wp::vec_t<3, wp::int32> var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_6;
    const wp::int32 var_7 = 2;
    const wp::int32 var_8 = 0;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::array_t<wp::vec_t<3, wp::float32>> var_11;
    wp::vec_t<3, wp::float32>* var_12;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_13;
    const wp::int32 var_14 = 2;
    const wp::int32 var_15 = 0;
    wp::int32 var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::array_t<wp::vec_t<3, wp::float32>> var_20;
    wp::vec_t<3, wp::float32>* var_21;
    wp::vec_t<3, wp::float32> var_22;
    const wp::int32 var_23 = 1;
    wp::vec_t<3, wp::float32> var_24;
    const wp::int32 var_25 = 1;
    wp::vec_t<3, wp::float32> var_26;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_27;
    const wp::int32 var_28 = 2;
    const wp::int32 var_29 = 1;
    wp::int32 var_30;
    wp::int32 var_31;
    wp::array_t<wp::vec_t<3, wp::float32>> var_32;
    wp::vec_t<3, wp::float32>* var_33;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_34;
    const wp::int32 var_35 = 2;
    const wp::int32 var_36 = 1;
    wp::int32 var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    wp::int32 var_40;
    wp::array_t<wp::vec_t<3, wp::float32>> var_41;
    wp::vec_t<3, wp::float32>* var_42;
    wp::vec_t<3, wp::float32> var_43;
    const wp::int32 var_44 = 1;
    wp::vec_t<3, wp::float32> var_45;
    const wp::int32 var_46 = 1;
    wp::vec_t<3, wp::float32> var_47;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_48;
    const wp::int32 var_49 = 2;
    const wp::int32 var_50 = 2;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::array_t<wp::vec_t<3, wp::float32>> var_53;
    wp::vec_t<3, wp::float32>* var_54;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_55;
    const wp::int32 var_56 = 2;
    const wp::int32 var_57 = 2;
    wp::int32 var_58;
    wp::int32 var_59;
    const wp::int32 var_60 = 1;
    wp::int32 var_61;
    wp::array_t<wp::vec_t<3, wp::float32>> var_62;
    wp::vec_t<3, wp::float32>* var_63;
    wp::vec_t<3, wp::float32> var_64;
    const wp::int32 var_65 = 1;
    wp::vec_t<3, wp::float32> var_66;
    const wp::int32 var_67 = 1;
    wp::vec_t<3, wp::float32> var_68;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_69;
    wp::array_t<wp::vec_t<3, wp::float32>> var_70;
    wp::vec_t<3, wp::float32>* var_71;
    wp::vec_t<3, wp::float32> var_72;
    const wp::int32 var_73 = 1;
    wp::vec_t<3, wp::float32> var_74;
    const wp::int32 var_75 = 0;
    wp::float32 var_76;
    const wp::int32 var_77 = 1;
    wp::float32 var_78;
    const wp::int32 var_79 = 2;
    wp::float32 var_80;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_81;
    const wp::int32 var_82 = 2;
    const wp::int32 var_83 = 0;
    wp::int32 var_84;
    wp::int32 var_85;
    const wp::int32 var_86 = 1;
    wp::int32 var_87;
    wp::array_t<wp::vec_t<3, wp::float32>> var_88;
    wp::vec_t<3, wp::float32>* var_89;
    wp::vec_t<3, wp::float32> var_90;
    const wp::int32 var_91 = 1;
    wp::vec_t<3, wp::float32> var_92;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_93;
    const wp::int32 var_94 = 2;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    wp::int32 var_97;
    const wp::int32 var_98 = 1;
    wp::int32 var_99;
    wp::array_t<wp::vec_t<3, wp::float32>> var_100;
    wp::vec_t<3, wp::float32>* var_101;
    wp::vec_t<3, wp::float32> var_102;
    const wp::int32 var_103 = 1;
    wp::vec_t<3, wp::float32> var_104;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_105;
    const wp::int32 var_106 = 2;
    const wp::int32 var_107 = 2;
    wp::int32 var_108;
    wp::int32 var_109;
    const wp::int32 var_110 = 1;
    wp::int32 var_111;
    wp::array_t<wp::vec_t<3, wp::float32>> var_112;
    wp::vec_t<3, wp::float32>* var_113;
    wp::vec_t<3, wp::float32> var_114;
    const wp::int32 var_115 = 1;
    wp::vec_t<3, wp::float32> var_116;
    wp::vec_t<3, wp::float32> var_117;
    const wp::int32 var_118 = 0;
    wp::float32 var_119;
    wp::float32 var_120;
    const wp::int32 var_121 = 0;
    wp::float32 var_122;
    wp::float32 var_123;
    wp::float32 var_124;
    const wp::int32 var_125 = 0;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    const wp::int32 var_129 = 0;
    const wp::int32 var_130 = 1;
    wp::float32 var_131;
    wp::float32 var_132;
    const wp::int32 var_133 = 1;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    const wp::int32 var_137 = 1;
    wp::float32 var_138;
    wp::float32 var_139;
    wp::float32 var_140;
    const wp::int32 var_141 = 1;
    const wp::int32 var_142 = 2;
    wp::float32 var_143;
    wp::float32 var_144;
    const wp::int32 var_145 = 2;
    wp::float32 var_146;
    wp::float32 var_147;
    wp::float32 var_148;
    const wp::int32 var_149 = 2;
    wp::float32 var_150;
    wp::float32 var_151;
    wp::float32 var_152;
    const wp::int32 var_153 = 2;
    wp::array_t<wp::int32>* var_154;
    const wp::int32 var_155 = 2;
    const wp::int32 var_156 = 0;
    wp::int32 var_157;
    wp::int32 var_158;
    wp::array_t<wp::int32> var_159;
    wp::int32* var_160;
    wp::int32 var_161;
    const wp::int32 var_162 = 1;
    wp::int32 var_163;
    wp::array_t<wp::int32>* var_164;
    const wp::int32 var_165 = 2;
    const wp::int32 var_166 = 1;
    wp::int32 var_167;
    wp::int32 var_168;
    wp::array_t<wp::int32> var_169;
    wp::int32* var_170;
    wp::int32 var_171;
    const wp::int32 var_172 = 1;
    wp::int32 var_173;
    wp::array_t<wp::int32>* var_174;
    const wp::int32 var_175 = 2;
    const wp::int32 var_176 = 2;
    wp::int32 var_177;
    wp::int32 var_178;
    wp::array_t<wp::int32> var_179;
    wp::int32* var_180;
    wp::int32 var_181;
    const wp::int32 var_182 = 1;
    wp::int32 var_183;
    bool var_184;
    const wp::int32 var_185 = 1;
    bool var_186;
    bool var_187;
    bool var_188;
    bool var_189;
    const wp::float32 var_190 = 0.0;
    const wp::float32 var_191 = 0.0;
    const wp::float32 var_192 = 1.0;
    wp::vec_t<3, wp::float32> var_193;
    wp::mat_t<6, 3, wp::float32>* var_194;
    const wp::int32 var_195 = 3;
    wp::vec_t<3, wp::float32> var_196;
    wp::mat_t<6, 3, wp::float32> var_197;
    wp::mat_t<6, 3, wp::float32>* var_198;
    const wp::int32 var_199 = 4;
    wp::vec_t<3, wp::float32> var_200;
    wp::mat_t<6, 3, wp::float32> var_201;
    wp::mat_t<6, 3, wp::float32>* var_202;
    const wp::int32 var_203 = 5;
    wp::vec_t<3, wp::float32> var_204;
    wp::mat_t<6, 3, wp::float32> var_205;
    bool var_206;
    const wp::int32 var_207 = 3;
    bool var_208;
    const wp::int32 var_209 = 2;
    bool var_210;
    wp::vec_t<3, wp::float32>* var_211;
    const wp::int32 var_212 = 0;
    wp::float32 var_213;
    wp::vec_t<3, wp::float32> var_214;
    wp::float32* var_215;
    wp::float32 var_216;
    wp::float32 var_217;
    const wp::float32 var_218 = 0.0;
    const wp::float32 var_219 = 0.0;
    wp::vec_t<3, wp::float32>* var_220;
    const wp::int32 var_221 = 1;
    wp::float32 var_222;
    wp::vec_t<3, wp::float32> var_223;
    wp::vec_t<3, wp::float32>* var_224;
    const wp::int32 var_225 = 2;
    wp::float32 var_226;
    wp::vec_t<3, wp::float32> var_227;
    wp::vec_t<3, wp::float32> var_228;
    SupportPoint_e82efc60 var_229;
    wp::vec_t<3, wp::float32>* var_230;
    const wp::float32 var_231 = 0.5;
    wp::float32 var_232;
    wp::float32 var_233;
    wp::vec_t<3, wp::float32> var_234;
    wp::vec_t<3, wp::float32> var_235;
    wp::vec_t<3, wp::float32> var_236;
    wp::vec_t<3, wp::float32>* var_237;
    const wp::int32 var_238 = 0;
    wp::float32* var_239;
    wp::vec_t<3, wp::float32> var_240;
    SupportPoint_e82efc60 var_241;
    wp::vec_t<3, wp::float32>* var_242;
    wp::vec_t<3, wp::float32> var_243;
    wp::vec_t<3, wp::float32> var_244;
    wp::vec_t<3, wp::float32> var_245;
    SupportPoint_e82efc60 var_246;
    wp::vec_t<3, wp::float32> var_247;
    bool var_248;
    const wp::int32 var_249 = 0;
    wp::float32 var_250;
    const wp::float32 var_251 = 0.0;
    bool var_252;
    const wp::int32 var_253 = 1;
    wp::float32 var_254;
    const wp::float32 var_255 = 0.0;
    bool var_256;
    const wp::int32 var_257 = 2;
    wp::float32 var_258;
    const wp::float32 var_259 = 0.0;
    bool var_260;
    const wp::int32 var_261 = 0;
    wp::float32 var_262;
    wp::vec_t<3, wp::float32> var_263;
    const wp::int32 var_264 = 1;
    wp::float32 var_265;
    wp::vec_t<3, wp::float32> var_266;
    wp::vec_t<3, wp::float32> var_267;
    const wp::int32 var_268 = 2;
    wp::float32 var_269;
    wp::vec_t<3, wp::float32> var_270;
    wp::vec_t<3, wp::float32> var_271;
    wp::vec_t<3, wp::float32> var_272;
    const wp::int32 var_273 = 1;
    wp::float32 var_274;
    const wp::int32 var_275 = 0;
    bool var_276;
    wp::vec_t<3, wp::float32> var_277;
    const wp::int32 var_278 = 0;
    wp::float32 var_279;
    const wp::int32 var_280 = 0;
    bool var_281;
    wp::vec_t<3, wp::float32> var_282;
    wp::vec_t<3, wp::float32> var_283;
    wp::float32 var_284;
    wp::vec_t<3, wp::float32> var_285;
    wp::vec_t<3, wp::float32> var_286;
    wp::vec_t<3, wp::float32> var_287;
    wp::vec_t<3, wp::float32> var_288;
    wp::float32 var_289;
    wp::float32 var_290;
    wp::vec_t<3, wp::float32> var_291;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_292;
    const wp::int32 var_293 = 2;
    const wp::int32 var_294 = 0;
    wp::int32 var_295;
    wp::int32 var_296;
    wp::array_t<wp::vec_t<3, wp::float32>> var_297;
    wp::vec_t<3, wp::float32>* var_298;
    wp::vec_t<3, wp::float32> var_299;
    const wp::int32 var_300 = 1;
    wp::vec_t<3, wp::float32> var_301;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_302;
    const wp::int32 var_303 = 2;
    const wp::int32 var_304 = 1;
    wp::int32 var_305;
    wp::int32 var_306;
    wp::array_t<wp::vec_t<3, wp::float32>> var_307;
    wp::vec_t<3, wp::float32>* var_308;
    wp::vec_t<3, wp::float32> var_309;
    const wp::int32 var_310 = 1;
    wp::vec_t<3, wp::float32> var_311;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_312;
    const wp::int32 var_313 = 2;
    const wp::int32 var_314 = 2;
    wp::int32 var_315;
    wp::int32 var_316;
    wp::array_t<wp::vec_t<3, wp::float32>> var_317;
    wp::vec_t<3, wp::float32>* var_318;
    wp::vec_t<3, wp::float32> var_319;
    const wp::int32 var_320 = 1;
    wp::vec_t<3, wp::float32> var_321;
    wp::vec_t<3, wp::float32> var_322;
    const wp::int32 var_323 = 0;
    wp::float32 var_324;
    wp::float32 var_325;
    const wp::int32 var_326 = 0;
    wp::float32 var_327;
    wp::float32 var_328;
    wp::float32 var_329;
    const wp::int32 var_330 = 0;
    wp::float32 var_331;
    wp::float32 var_332;
    wp::float32 var_333;
    const wp::int32 var_334 = 0;
    const wp::int32 var_335 = 1;
    wp::float32 var_336;
    wp::float32 var_337;
    const wp::int32 var_338 = 1;
    wp::float32 var_339;
    wp::float32 var_340;
    wp::float32 var_341;
    const wp::int32 var_342 = 1;
    wp::float32 var_343;
    wp::float32 var_344;
    wp::float32 var_345;
    const wp::int32 var_346 = 1;
    const wp::int32 var_347 = 2;
    wp::float32 var_348;
    wp::float32 var_349;
    const wp::int32 var_350 = 2;
    wp::float32 var_351;
    wp::float32 var_352;
    wp::float32 var_353;
    const wp::int32 var_354 = 2;
    wp::float32 var_355;
    wp::float32 var_356;
    wp::float32 var_357;
    const wp::int32 var_358 = 2;
    wp::array_t<wp::float32>* var_359;
    wp::array_t<wp::float32> var_360;
    wp::float32* var_361;
    wp::float32 var_362;
    const wp::int32 var_363 = 1;
    wp::float32 var_364;
    wp::float32 var_365;
    //---------
    // forward
    // def _epa_witness(                                                                      <L 976>
    // face = _get_face_verts(pt.face[face_idx])                                              <L 979>
    var_0 = &((var_pt).face);
    var_1 = wp::load(var_0);
    var_2 = wp::address(var_1, var_face_idx);
    var_5 = wp::load(var_2, var_1, var_4);
    var_3 = _get_face_verts_0(var_5);
    // v1 = pt.vert[2 * face[0]] - pt.vert[2 * face[0] + 1]                                   <L 981>
    var_6 = &((var_pt).vert);
    var_9 = wp::extract(var_3, var_8);
    var_10 = wp::mul(var_7, var_9);
    var_11 = wp::load(var_6);
    var_12 = wp::address(var_11, var_10);
    var_13 = &((var_pt).vert);
    var_16 = wp::extract(var_3, var_15);
    var_17 = wp::mul(var_14, var_16);
    var_19 = wp::add(var_17, var_18);
    var_20 = wp::load(var_13);
    var_21 = wp::address(var_20, var_19);
    var_24 = wp::load(var_12, var_11, var_23);
    var_26 = wp::load(var_21, var_20, var_25);
    var_22 = wp::sub(var_24, var_26);
    // v2 = pt.vert[2 * face[1]] - pt.vert[2 * face[1] + 1]                                   <L 982>
    var_27 = &((var_pt).vert);
    var_30 = wp::extract(var_3, var_29);
    var_31 = wp::mul(var_28, var_30);
    var_32 = wp::load(var_27);
    var_33 = wp::address(var_32, var_31);
    var_34 = &((var_pt).vert);
    var_37 = wp::extract(var_3, var_36);
    var_38 = wp::mul(var_35, var_37);
    var_40 = wp::add(var_38, var_39);
    var_41 = wp::load(var_34);
    var_42 = wp::address(var_41, var_40);
    var_45 = wp::load(var_33, var_32, var_44);
    var_47 = wp::load(var_42, var_41, var_46);
    var_43 = wp::sub(var_45, var_47);
    // v3 = pt.vert[2 * face[2]] - pt.vert[2 * face[2] + 1]                                   <L 983>
    var_48 = &((var_pt).vert);
    var_51 = wp::extract(var_3, var_50);
    var_52 = wp::mul(var_49, var_51);
    var_53 = wp::load(var_48);
    var_54 = wp::address(var_53, var_52);
    var_55 = &((var_pt).vert);
    var_58 = wp::extract(var_3, var_57);
    var_59 = wp::mul(var_56, var_58);
    var_61 = wp::add(var_59, var_60);
    var_62 = wp::load(var_55);
    var_63 = wp::address(var_62, var_61);
    var_66 = wp::load(var_54, var_53, var_65);
    var_68 = wp::load(var_63, var_62, var_67);
    var_64 = wp::sub(var_66, var_68);
    // coordinates = _tri_affine_coord(v1, v2, v3, pt.face_pr[face_idx])                      <L 985>
    var_69 = &((var_pt).face_pr);
    var_70 = wp::load(var_69);
    var_71 = wp::address(var_70, var_face_idx);
    var_74 = wp::load(var_71, var_70, var_73);
    var_72 = _tri_affine_coord_0(var_22, var_43, var_64, var_74);
    // l1 = coordinates[0]                                                                    <L 986>
    var_76 = wp::extract(var_72, var_75);
    // l2 = coordinates[1]                                                                    <L 987>
    var_78 = wp::extract(var_72, var_77);
    // l3 = coordinates[2]                                                                    <L 988>
    var_80 = wp::extract(var_72, var_79);
    // v1 = pt.vert[2 * face[0] + 1]                                                          <L 991>
    var_81 = &((var_pt).vert);
    var_84 = wp::extract(var_3, var_83);
    var_85 = wp::mul(var_82, var_84);
    var_87 = wp::add(var_85, var_86);
    var_88 = wp::load(var_81);
    var_89 = wp::address(var_88, var_87);
    var_92 = wp::load(var_89, var_88, var_91);
    var_90 = wp::copy(var_92);
    // v2 = pt.vert[2 * face[1] + 1]                                                          <L 992>
    var_93 = &((var_pt).vert);
    var_96 = wp::extract(var_3, var_95);
    var_97 = wp::mul(var_94, var_96);
    var_99 = wp::add(var_97, var_98);
    var_100 = wp::load(var_93);
    var_101 = wp::address(var_100, var_99);
    var_104 = wp::load(var_101, var_100, var_103);
    var_102 = wp::copy(var_104);
    // v3 = pt.vert[2 * face[2] + 1]                                                          <L 993>
    var_105 = &((var_pt).vert);
    var_108 = wp::extract(var_3, var_107);
    var_109 = wp::mul(var_106, var_108);
    var_111 = wp::add(var_109, var_110);
    var_112 = wp::load(var_105);
    var_113 = wp::address(var_112, var_111);
    var_116 = wp::load(var_113, var_112, var_115);
    var_114 = wp::copy(var_116);
    // x2 = wp.vec3()                                                                         <L 994>
    var_117 = wp::vec_t<3, wp::float32>();
    // x2[0] = v1[0] * l1 + v2[0] * l2 + v3[0] * l3                                           <L 995>
    var_119 = wp::extract(var_90, var_118);
    var_120 = wp::mul(var_119, var_76);
    var_122 = wp::extract(var_102, var_121);
    var_123 = wp::mul(var_122, var_78);
    var_124 = wp::add(var_120, var_123);
    var_126 = wp::extract(var_114, var_125);
    var_127 = wp::mul(var_126, var_80);
    var_128 = wp::add(var_124, var_127);
    wp::assign_inplace(var_117, var_129, var_128);
    // x2[1] = v1[1] * l1 + v2[1] * l2 + v3[1] * l3                                           <L 996>
    var_131 = wp::extract(var_90, var_130);
    var_132 = wp::mul(var_131, var_76);
    var_134 = wp::extract(var_102, var_133);
    var_135 = wp::mul(var_134, var_78);
    var_136 = wp::add(var_132, var_135);
    var_138 = wp::extract(var_114, var_137);
    var_139 = wp::mul(var_138, var_80);
    var_140 = wp::add(var_136, var_139);
    wp::assign_inplace(var_117, var_141, var_140);
    // x2[2] = v1[2] * l1 + v2[2] * l2 + v3[2] * l3                                           <L 997>
    var_143 = wp::extract(var_90, var_142);
    var_144 = wp::mul(var_143, var_76);
    var_146 = wp::extract(var_102, var_145);
    var_147 = wp::mul(var_146, var_78);
    var_148 = wp::add(var_144, var_147);
    var_150 = wp::extract(var_114, var_149);
    var_151 = wp::mul(var_150, var_80);
    var_152 = wp::add(var_148, var_151);
    wp::assign_inplace(var_117, var_153, var_152);
    // i1 = pt.vert_index[2 * face[0]]                                                        <L 1000>
    var_154 = &((var_pt).vert_index);
    var_157 = wp::extract(var_3, var_156);
    var_158 = wp::mul(var_155, var_157);
    var_159 = wp::load(var_154);
    var_160 = wp::address(var_159, var_158);
    var_163 = wp::load(var_160, var_159, var_162);
    var_161 = wp::copy(var_163);
    // i2 = pt.vert_index[2 * face[1]]                                                        <L 1001>
    var_164 = &((var_pt).vert_index);
    var_167 = wp::extract(var_3, var_166);
    var_168 = wp::mul(var_165, var_167);
    var_169 = wp::load(var_164);
    var_170 = wp::address(var_169, var_168);
    var_173 = wp::load(var_170, var_169, var_172);
    var_171 = wp::copy(var_173);
    // i3 = pt.vert_index[2 * face[2]]                                                        <L 1002>
    var_174 = &((var_pt).vert_index);
    var_177 = wp::extract(var_3, var_176);
    var_178 = wp::mul(var_175, var_177);
    var_179 = wp::load(var_174);
    var_180 = wp::address(var_179, var_178);
    var_183 = wp::load(var_180, var_179, var_182);
    var_181 = wp::copy(var_183);
    // if geomtype1 == GeomType.HFIELD and (i1 != i2 or i1 != i3):                            <L 1003>
    var_186 = (var_geomtype1 == var_185);
    var_184 = var_186;
    if (var_184) {
        var_188 = (var_161 != var_171);
        var_187 = var_188;
        if (!var_187) {
            var_189 = (var_161 != var_181);
            var_187 = var_187 || var_189;
        }
        var_184 = var_184 && var_187;
    }
    if (var_184) {
        // n = wp.vec3(0.0, 0.0, 1.0)                                                         <L 1005>
        var_193 = wp::vec_t<3, wp::float32>(var_190, var_191, var_192);
        // a = geom1.polyvert[3]                                                              <L 1008>
        var_194 = &((var_geom1).polyvert);
        var_197 = wp::load(var_194);
        var_196 = wp::extract(var_197, var_195);
        // b = geom1.polyvert[4]                                                              <L 1009>
        var_198 = &((var_geom1).polyvert);
        var_201 = wp::load(var_198);
        var_200 = wp::extract(var_201, var_199);
        // c = geom1.polyvert[5]                                                              <L 1010>
        var_202 = &((var_geom1).polyvert);
        var_205 = wp::load(var_202);
        var_204 = wp::extract(var_205, var_203);
        // if geomtype2 == GeomType.CAPSULE or geomtype2 == GeomType.SPHERE:                  <L 1013>
        var_208 = (var_geomtype2 == var_207);
        var_206 = var_208;
        if (!var_206) {
            var_210 = (var_geomtype2 == var_209);
            var_206 = var_206 || var_210;
        }
        if (var_206) {
            // radius = geom2.size[0]                                                         <L 1014>
            var_211 = &((var_geom2).size);
            var_214 = wp::load(var_211);
            var_213 = wp::extract(var_214, var_212);
            // margin = geom2.margin                                                          <L 1015>
            var_215 = &((var_geom2).margin);
            var_217 = wp::load(var_215);
            var_216 = wp::copy(var_217);
            // geom2.margin = 0.0                                                             <L 1016>
            var_geom2.margin = var_218;
            // geom2.size = wp.vec3(0.0, geom2.size[1], geom2.size[2])                        <L 1017>
            var_220 = &((var_geom2).size);
            var_223 = wp::load(var_220);
            var_222 = wp::extract(var_223, var_221);
            var_224 = &((var_geom2).size);
            var_227 = wp::load(var_224);
            var_226 = wp::extract(var_227, var_225);
            var_228 = wp::vec_t<3, wp::float32>(var_219, var_222, var_226);
            var_geom2.size = var_228;
            // sp = support(geom2, geomtype2, x2)                                             <L 1018>
            var_229 = support_0(var_geom2, var_geomtype2, var_117);
            // x2 = sp.point - (0.5 * margin + radius) * n                                    <L 1019>
            var_230 = &((var_229).point);
            var_232 = wp::mul(var_231, var_216);
            var_233 = wp::add(var_232, var_213);
            var_234 = wp::mul(var_233, var_193);
            var_236 = wp::load(var_230);
            var_235 = wp::sub(var_236, var_234);
            // geom2.size[0] = radius                                                         <L 1020>
            var_237 = &((var_geom2).size);
            var_239 = wp::indexref(var_237, var_238);
            wp::store(var_239, var_213);
            // geom2.margin = margin                                                          <L 1021>
            var_geom2.margin = var_216;
        }
        else {
            // x2 = wp.normalize(x2)                                                          <L 1023>
            var_240 = wp::normalize(var_117);
            // sp = support(geom2, geomtype2, x2)                                             <L 1024>
            var_241 = support_0(var_geom2, var_geomtype2, var_240);
            // x2 = sp.point                                                                  <L 1025>
            var_242 = &((var_241).point);
            var_244 = wp::load(var_242);
            var_243 = wp::copy(var_244);
        }
        var_245 = wp::where(var_206, var_235, var_243);
        var_246 = wp::where(var_206, var_229, var_241);
        // coordinates2 = _tri_affine_coord(a, b, c, x2)                                      <L 1027>
        var_247 = _tri_affine_coord_0(var_196, var_200, var_204, var_245);
        // if coordinates2[0] > 0.0 and coordinates2[1] > 0.0 and coordinates2[2] > 0.0:       <L 1028>
        var_250 = wp::extract(var_247, var_249);
        var_252 = (var_250 > var_251);
        var_248 = var_252;
        if (var_248) {
            var_254 = wp::extract(var_247, var_253);
            var_256 = (var_254 > var_255);
            var_248 = var_248 && var_256;
        }
        if (var_248) {
            var_258 = wp::extract(var_247, var_257);
            var_260 = (var_258 > var_259);
            var_248 = var_248 && var_260;
        }
        if (var_248) {
            // x1 = coordinates2[0] * a + coordinates2[1] * b + coordinates2[2] * c           <L 1029>
            var_262 = wp::extract(var_247, var_261);
            var_263 = wp::mul(var_262, var_196);
            var_265 = wp::extract(var_247, var_264);
            var_266 = wp::mul(var_265, var_200);
            var_267 = wp::add(var_263, var_266);
            var_269 = wp::extract(var_247, var_268);
            var_270 = wp::mul(var_269, var_204);
            var_271 = wp::add(var_267, var_270);
        }
        else {
            // p = c                                                                          <L 1031>
            var_272 = wp::copy(var_204);
            // p = wp.where(coordinates2[1] > 0, b, p)                                        <L 1032>
            var_274 = wp::extract(var_247, var_273);
            var_276 = (var_274 > var_275);
            var_277 = wp::where(var_276, var_200, var_272);
            // p = wp.where(coordinates2[0] > 0, a, p)                                        <L 1033>
            var_279 = wp::extract(var_247, var_278);
            var_281 = (var_279 > var_280);
            var_282 = wp::where(var_281, var_196, var_277);
            // x1 = x2 - wp.dot(x2 - p, n) * n                                                <L 1034>
            var_283 = wp::sub(var_245, var_282);
            var_284 = wp::dot(var_283, var_193);
            var_285 = wp::mul(var_284, var_193);
            var_286 = wp::sub(var_245, var_285);
        }
        var_287 = wp::where(var_248, var_271, var_286);
        // return x1, x2, -wp.norm_l2(x1 - x2)                                                <L 1035>
        var_288 = wp::sub(var_287, var_245);
        var_289 = norm_l2_0(var_288);
        var_290 = wp::neg(var_289);
        ret_0 = var_287;
        ret_1 = var_245;
        ret_2 = var_290;
        return;
    }
    var_291 = wp::where(var_184, var_245, var_117);
    // v1 = pt.vert[2 * face[0]]                                                              <L 1038>
    var_292 = &((var_pt).vert);
    var_295 = wp::extract(var_3, var_294);
    var_296 = wp::mul(var_293, var_295);
    var_297 = wp::load(var_292);
    var_298 = wp::address(var_297, var_296);
    var_301 = wp::load(var_298, var_297, var_300);
    var_299 = wp::copy(var_301);
    // v2 = pt.vert[2 * face[1]]                                                              <L 1039>
    var_302 = &((var_pt).vert);
    var_305 = wp::extract(var_3, var_304);
    var_306 = wp::mul(var_303, var_305);
    var_307 = wp::load(var_302);
    var_308 = wp::address(var_307, var_306);
    var_311 = wp::load(var_308, var_307, var_310);
    var_309 = wp::copy(var_311);
    // v3 = pt.vert[2 * face[2]]                                                              <L 1040>
    var_312 = &((var_pt).vert);
    var_315 = wp::extract(var_3, var_314);
    var_316 = wp::mul(var_313, var_315);
    var_317 = wp::load(var_312);
    var_318 = wp::address(var_317, var_316);
    var_321 = wp::load(var_318, var_317, var_320);
    var_319 = wp::copy(var_321);
    // x1 = wp.vec3()                                                                         <L 1041>
    var_322 = wp::vec_t<3, wp::float32>();
    // x1[0] = v1[0] * l1 + v2[0] * l2 + v3[0] * l3                                           <L 1042>
    var_324 = wp::extract(var_299, var_323);
    var_325 = wp::mul(var_324, var_76);
    var_327 = wp::extract(var_309, var_326);
    var_328 = wp::mul(var_327, var_78);
    var_329 = wp::add(var_325, var_328);
    var_331 = wp::extract(var_319, var_330);
    var_332 = wp::mul(var_331, var_80);
    var_333 = wp::add(var_329, var_332);
    wp::assign_inplace(var_322, var_334, var_333);
    // x1[1] = v1[1] * l1 + v2[1] * l2 + v3[1] * l3                                           <L 1043>
    var_336 = wp::extract(var_299, var_335);
    var_337 = wp::mul(var_336, var_76);
    var_339 = wp::extract(var_309, var_338);
    var_340 = wp::mul(var_339, var_78);
    var_341 = wp::add(var_337, var_340);
    var_343 = wp::extract(var_319, var_342);
    var_344 = wp::mul(var_343, var_80);
    var_345 = wp::add(var_341, var_344);
    wp::assign_inplace(var_322, var_346, var_345);
    // x1[2] = v1[2] * l1 + v2[2] * l2 + v3[2] * l3                                           <L 1044>
    var_348 = wp::extract(var_299, var_347);
    var_349 = wp::mul(var_348, var_76);
    var_351 = wp::extract(var_309, var_350);
    var_352 = wp::mul(var_351, var_78);
    var_353 = wp::add(var_349, var_352);
    var_355 = wp::extract(var_319, var_354);
    var_356 = wp::mul(var_355, var_80);
    var_357 = wp::add(var_353, var_356);
    wp::assign_inplace(var_322, var_358, var_357);
    // return x1, x2, -wp.sqrt(pt.face_norm2[face_idx])                                       <L 1046>
    var_359 = &((var_pt).face_norm2);
    var_360 = wp::load(var_359);
    var_361 = wp::address(var_360, var_face_idx);
    var_364 = wp::load(var_361, var_360, var_363);
    var_362 = wp::sqrt(var_364);
    var_365 = wp::neg(var_362);
    ret_0 = var_322;
    ret_1 = var_291;
    ret_2 = var_365;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1347
static void _epa_0(
    wp::float32 var_tolerance,
    wp::int32 var_epa_iterations,
    Polytope_10582b13 var_pt,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    bool var_is_discrete,
    bool var_warn_overflow,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> var_overflow_out,
    wp::float32 & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::int32 & ret_3)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 1e+30;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::int32 var_3 = -1;
    wp::int32 var_4;
    const wp::int32 var_5 = -1;
    wp::int32 var_6;
    const wp::float32 var_7 = 1e-07;
    wp::float32 var_8;
    wp::int32* var_9;
    wp::int32 var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1000;
    wp::int32 var_13;
    wp::range_t var_14;
    wp::int32 var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = -1;
    wp::int32 var_18;
    wp::float32 var_19;
    wp::int32* var_20;
    wp::range_t var_21;
    wp::int32 var_22;
    wp::int32 var_23;
    bool var_24;
    wp::array_t<wp::int32>* var_25;
    wp::array_t<wp::int32> var_26;
    wp::int32* var_27;
    bool var_28;
    const wp::int32 var_29 = 1;
    wp::int32 var_30;
    bool var_31;
    wp::array_t<wp::float32>* var_32;
    wp::array_t<wp::float32> var_33;
    wp::float32* var_34;
    bool var_35;
    const wp::int32 var_36 = 1;
    wp::float32 var_37;
    wp::int32 var_38;
    wp::array_t<wp::float32>* var_39;
    wp::array_t<wp::float32> var_40;
    wp::float32* var_41;
    wp::float32 var_42;
    const wp::int32 var_43 = 1;
    wp::float32 var_44;
    wp::int32 var_45;
    wp::float32 var_46;
    bool var_47;
    bool var_48;
    const wp::int32 var_49 = 0;
    bool var_50;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::int32 var_53;
    const wp::float32 var_54 = 0.0;
    bool var_55;
    wp::int32 var_56;
    wp::int32 var_57;
    wp::float32 var_58;
    wp::int32* var_59;
    wp::int32 var_60;
    wp::int32 var_61;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_62;
    wp::array_t<wp::vec_t<3, wp::float32>> var_63;
    wp::vec_t<3, wp::float32>* var_64;
    wp::vec_t<3, wp::float32> var_65;
    const wp::int32 var_66 = 1;
    wp::vec_t<3, wp::float32> var_67;
    wp::vec_t<3, wp::float32> var_68;
    wp::int32 var_69;
    wp::int32 var_70;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_71;
    const wp::int32 var_72 = 2;
    wp::int32 var_73;
    wp::array_t<wp::vec_t<3, wp::float32>> var_74;
    wp::vec_t<3, wp::float32>* var_75;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_76;
    const wp::int32 var_77 = 2;
    wp::int32 var_78;
    const wp::int32 var_79 = 1;
    wp::int32 var_80;
    wp::array_t<wp::vec_t<3, wp::float32>> var_81;
    wp::vec_t<3, wp::float32>* var_82;
    wp::vec_t<3, wp::float32> var_83;
    const wp::int32 var_84 = 1;
    wp::vec_t<3, wp::float32> var_85;
    const wp::int32 var_86 = 1;
    wp::vec_t<3, wp::float32> var_87;
    wp::int32* var_88;
    const wp::int32 var_89 = 1;
    wp::int32 var_90;
    wp::int32 var_91;
    wp::float32 var_92;
    wp::float32 var_93;
    bool var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    bool var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::int32 var_103;
    wp::int32 var_104;
    bool var_105;
    const bool var_106 = false;
    bool var_107;
    wp::int32* var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    wp::int32 var_111;
    wp::range_t var_112;
    wp::int32 var_113;
    bool var_114;
    wp::array_t<wp::int32>* var_115;
    const wp::int32 var_116 = 2;
    wp::int32 var_117;
    wp::array_t<wp::int32> var_118;
    wp::int32* var_119;
    wp::array_t<wp::int32>* var_120;
    const wp::int32 var_121 = 2;
    wp::int32 var_122;
    wp::array_t<wp::int32> var_123;
    wp::int32* var_124;
    bool var_125;
    const wp::int32 var_126 = 1;
    wp::int32 var_127;
    const wp::int32 var_128 = 1;
    wp::int32 var_129;
    wp::array_t<wp::int32>* var_130;
    const wp::int32 var_131 = 2;
    wp::int32 var_132;
    const wp::int32 var_133 = 1;
    wp::int32 var_134;
    wp::array_t<wp::int32> var_135;
    wp::int32* var_136;
    wp::array_t<wp::int32>* var_137;
    const wp::int32 var_138 = 2;
    wp::int32 var_139;
    const wp::int32 var_140 = 1;
    wp::int32 var_141;
    wp::array_t<wp::int32> var_142;
    wp::int32* var_143;
    bool var_144;
    const wp::int32 var_145 = 1;
    wp::int32 var_146;
    const wp::int32 var_147 = 1;
    wp::int32 var_148;
    const bool var_149 = true;
    bool var_150;
    wp::float32 var_151;
    wp::float32 var_152;
    wp::int32 var_153;
    wp::int32 var_154;
    wp::float32 var_155;
    wp::float32 var_156;
    wp::int32 var_157;
    wp::int32 var_158;
    wp::int32 var_159;
    const wp::int32 var_160 = 1;
    wp::int32 var_161;
    wp::array_t<wp::int32>* var_162;
    wp::array_t<wp::int32> var_163;
    wp::int32* var_164;
    wp::int32 var_165;
    const wp::int32 var_166 = 1;
    wp::int32 var_167;
    wp::array_t<wp::int32>* var_168;
    wp::array_t<wp::int32> var_169;
    wp::array_t<wp::int32>* var_170;
    wp::array_t<wp::int32> var_171;
    wp::int32* var_172;
    wp::vec_t<3, wp::int32> var_173;
    const wp::int32 var_174 = 1;
    wp::int32 var_175;
    const wp::int32 var_176 = 0;
    wp::int32 var_177;
    const wp::int32 var_178 = 1;
    wp::int32 var_179;
    wp::int32 var_180;
    const wp::int32 var_181 = 1;
    wp::int32 var_182;
    const wp::int32 var_183 = 2;
    wp::int32 var_184;
    wp::int32 var_185;
    const wp::int32 var_186 = 2;
    wp::int32 var_187;
    const wp::int32 var_188 = 0;
    wp::int32 var_189;
    wp::int32 var_190;
    wp::int32* var_191;
    const wp::int32 var_192 = -1;
    bool var_193;
    wp::int32 var_194;
    bool var_195;
    const wp::str var_196 = "Warning: EPA horizon = %d isn't large enough.\nTo disable the print warning: m.opt.warn_overflow &= ~mjw.OverflowType.EPA_HORIZON (or = 0 for all)\n";
    wp::array_t<wp::int32>* var_197;
    wp::shape_t* var_198;
    const wp::int32 var_199 = 0;
    wp::int32 var_200;
    wp::shape_t var_201;
    const wp::int32 var_202 = 256;
    const wp::int32 var_203 = 256;
    wp::int32 var_204;
    const wp::int32 var_205 = -1;
    wp::float32 var_206;
    wp::float32 var_207;
    wp::int32 var_208;
    wp::int32 var_209;
    wp::int32 var_210;
    wp::int32* var_211;
    wp::range_t var_212;
    wp::int32 var_213;
    wp::int32 var_214;
    wp::array_t<wp::int32>* var_215;
    wp::array_t<wp::int32> var_216;
    wp::int32* var_217;
    bool var_218;
    const wp::int32 var_219 = 1;
    wp::int32 var_220;
    wp::array_t<wp::vec_t<3, wp::float32>>* var_221;
    wp::array_t<wp::vec_t<3, wp::float32>> var_222;
    wp::vec_t<3, wp::float32>* var_223;
    wp::float32 var_224;
    const wp::int32 var_225 = 1;
    wp::vec_t<3, wp::float32> var_226;
    wp::array_t<wp::float32>* var_227;
    wp::array_t<wp::float32> var_228;
    wp::float32* var_229;
    wp::float32 var_230;
    const wp::int32 var_231 = 1;
    wp::float32 var_232;
    const wp::float32 var_233 = 1e-10;
    bool var_234;
    wp::array_t<wp::int32>* var_235;
    wp::array_t<wp::int32> var_236;
    wp::int32* var_237;
    bool var_238;
    const wp::int32 var_239 = 1;
    wp::int32 var_240;
    const wp::int32 var_241 = 1;
    wp::int32 var_242;
    wp::int32 var_243;
    wp::array_t<wp::int32>* var_244;
    wp::array_t<wp::int32> var_245;
    wp::int32* var_246;
    wp::int32 var_247;
    const wp::int32 var_248 = 1;
    wp::int32 var_249;
    wp::array_t<wp::int32>* var_250;
    wp::array_t<wp::int32> var_251;
    wp::array_t<wp::int32>* var_252;
    wp::array_t<wp::int32> var_253;
    wp::int32* var_254;
    wp::vec_t<3, wp::int32> var_255;
    const wp::int32 var_256 = 1;
    wp::int32 var_257;
    const wp::int32 var_258 = 0;
    wp::int32 var_259;
    const wp::int32 var_260 = 1;
    wp::int32 var_261;
    wp::int32 var_262;
    const wp::int32 var_263 = 1;
    wp::int32 var_264;
    const wp::int32 var_265 = 2;
    wp::int32 var_266;
    wp::int32 var_267;
    const wp::int32 var_268 = 2;
    wp::int32 var_269;
    const wp::int32 var_270 = 0;
    wp::int32 var_271;
    wp::int32 var_272;
    wp::int32* var_273;
    const wp::int32 var_274 = -1;
    bool var_275;
    wp::int32 var_276;
    bool var_277;
    const wp::str var_278 = "Warning: EPA horizon = %d isn't large enough.\nTo disable the print warning: m.opt.warn_overflow &= ~mjw.OverflowType.EPA_HORIZON (or = 0 for all)\n";
    wp::array_t<wp::int32>* var_279;
    wp::shape_t* var_280;
    const wp::int32 var_281 = 0;
    wp::int32 var_282;
    wp::shape_t var_283;
    const wp::int32 var_284 = 256;
    const wp::int32 var_285 = 256;
    wp::int32 var_286;
    const wp::int32 var_287 = -1;
    wp::int32 var_288;
    wp::vec_t<3, wp::int32> var_289;
    wp::int32 var_290;
    wp::vec_t<3, wp::int32> var_291;
    wp::int32* var_292;
    wp::range_t var_293;
    wp::int32 var_294;
    wp::int32 var_295;
    wp::array_t<wp::int32>* var_296;
    wp::array_t<wp::int32> var_297;
    wp::int32* var_298;
    wp::vec_t<2, wp::int32> var_299;
    const wp::int32 var_300 = 1;
    wp::int32 var_301;
    wp::int32* var_302;
    const wp::int32 var_303 = 0;
    wp::int32 var_304;
    const wp::int32 var_305 = 1;
    wp::int32 var_306;
    wp::float32 var_307;
    wp::int32 var_308;
    const wp::float32 var_309 = 0.0;
    bool var_310;
    const wp::int32 var_311 = -1;
    wp::int32* var_312;
    const wp::int32 var_313 = 1;
    wp::int32 var_314;
    wp::int32 var_315;
    bool var_316;
    bool var_317;
    bool var_318;
    const wp::int32 var_319 = 1;
    wp::int32 var_320;
    wp::array_t<wp::int32>* var_321;
    wp::int32* var_322;
    const wp::int32 var_323 = 1;
    wp::int32 var_324;
    wp::int32 var_325;
    wp::array_t<wp::int32> var_326;
    wp::int32* var_327;
    wp::int32 var_328;
    const wp::int32 var_329 = 1;
    wp::int32 var_330;
    wp::array_t<wp::int32>* var_331;
    wp::int32* var_332;
    const wp::int32 var_333 = 1;
    wp::int32 var_334;
    wp::int32 var_335;
    wp::array_t<wp::int32> var_336;
    wp::int32 var_337;
    bool var_338;
    const wp::int32 var_339 = 0;
    bool var_340;
    const wp::int32 var_341 = -1;
    bool var_342;
    wp::float32 var_343;
    wp::float32 var_344;
    wp::int32 var_345;
    wp::int32 var_346;
    wp::int32 var_347;
    const wp::int32 var_348 = 0;
    const wp::int32 var_349 = -1;
    bool var_350;
    wp::vec_t<3, wp::float32> var_351;
    wp::vec_t<3, wp::float32> var_352;
    wp::float32 var_353;
    const wp::float32 var_354 = 0.0;
    wp::vec_t<3, wp::float32> var_355;
    wp::vec_t<3, wp::float32> var_356;
    const wp::int32 var_357 = -1;
    //---------
    // forward
    // def _epa(                                                                              <L 1348>
    // upper = FLOAT_MAX                                                                      <L 1364>
    var_1 = wp::copy(var_0);
    // upper2 = FLOAT_MAX                                                                     <L 1365>
    var_2 = wp::copy(var_0);
    // idx = int(-1)                                                                          <L 1366>
    var_4 = wp::int(var_3);
    // pidx = int(-1)                                                                         <L 1367>
    var_6 = wp::int(var_5);
    // epsilon = wp.where(is_discrete, MIN_EPATOL, tolerance)                                 <L 1368>
    var_8 = wp::where(var_is_discrete, var_7, var_tolerance);
    // nvalid = pt.nface  # number of potential faces for expanding the polytope              <L 1369>
    var_9 = &((var_pt).nface);
    var_11 = wp::load(var_9);
    var_10 = wp::copy(var_11);
    // epa_iterations = wp.min(epa_iterations, 1000)                                          <L 1374>
    var_13 = wp::min(var_epa_iterations, var_12);
    // for _ in range(epa_iterations):                                                        <L 1375>
    var_14 = wp::range(var_13);
    start_for_0:;
        if (iter_cmp(var_14) == 0) goto end_for_0;
        var_15 = wp::iter_next(var_14);
        // pidx = idx                                                                         <L 1376>
        var_16 = wp::copy(var_4);
        // idx = int(-1)                                                                      <L 1377>
        var_18 = wp::int(var_17);
        // lower2 = float(FLOAT_MAX)                                                          <L 1378>
        var_19 = wp::float(var_0);
        // for i in range(pt.nface):                                                          <L 1381>
        var_20 = &((var_pt).nface);
        var_22 = wp::load(var_20);
        var_21 = wp::range(var_22);
        start_for_2:;
            if (iter_cmp(var_21) == 0) goto end_for_2;
            var_23 = wp::iter_next(var_21);
            // if not _is_invalid_face(pt.face[i]) and pt.face_norm2[i] < lower2:             <L 1382>
            var_25 = &((var_pt).face);
            var_26 = wp::load(var_25);
            var_27 = wp::address(var_26, var_23);
            var_30 = wp::load(var_27, var_26, var_29);
            var_28 = _is_invalid_face_0(var_30);
            var_31 = wp::unot(var_28);
            var_24 = var_31;
            if (var_24) {
                var_32 = &((var_pt).face_norm2);
                var_33 = wp::load(var_32);
                var_34 = wp::address(var_33, var_23);
                var_37 = wp::load(var_34, var_33, var_36);
                var_35 = (var_37 < var_19);
                var_24 = var_24 && var_35;
            }
            if (var_24) {
                // idx = i                                                                    <L 1383>
                var_38 = wp::copy(var_23);
                // lower2 = pt.face_norm2[i]                                                  <L 1384>
                var_39 = &((var_pt).face_norm2);
                var_40 = wp::load(var_39);
                var_41 = wp::address(var_40, var_23);
                var_44 = wp::load(var_41, var_40, var_43);
                var_42 = wp::copy(var_44);
            }
            var_45 = wp::where(var_24, var_38, var_18);
            var_46 = wp::where(var_24, var_42, var_19);
            wp::assign(var_18, var_45);
            wp::assign(var_19, var_46);
            goto start_for_2;
        end_for_2:;
        // if lower2 > upper2 or idx < 0:                                                     <L 1387>
        var_48 = (var_19 > var_2);
        var_47 = var_48;
        if (!var_47) {
            var_50 = (var_18 < var_49);
            var_47 = var_47 || var_50;
        }
        if (var_47) {
            // idx = pidx                                                                     <L 1388>
            var_51 = wp::copy(var_16);
            // break                                                                          <L 1389>
            wp::assign(var_4, var_51);
            wp::assign(var_6, var_16);
            goto end_for_0;
        }
        var_52 = wp::where(var_47, var_4, var_18);
        var_53 = wp::where(var_47, var_6, var_16);
        // if lower2 <= 0.0:                                                                  <L 1392>
        var_55 = (var_19 <= var_54);
        if (var_55) {
            // break                                                                          <L 1393>
            wp::assign(var_4, var_52);
            wp::assign(var_6, var_53);
            goto end_for_0;
        }
        var_56 = wp::where(var_55, var_4, var_52);
        var_57 = wp::where(var_55, var_6, var_53);
        // lower = wp.sqrt(lower2)                                                            <L 1396>
        var_58 = wp::sqrt(var_19);
        // wi = pt.nvert                                                                      <L 1397>
        var_59 = &((var_pt).nvert);
        var_61 = wp::load(var_59);
        var_60 = wp::copy(var_61);
        // face_pr = pt.face_pr[idx]                                                          <L 1398>
        var_62 = &((var_pt).face_pr);
        var_63 = wp::load(var_62);
        var_64 = wp::address(var_63, var_56);
        var_67 = wp::load(var_64, var_63, var_66);
        var_65 = wp::copy(var_67);
        // i1, i2 = _epa_support(pt, wi, geom1, geom2, geomtype1, geomtype2, face_pr / lower)       <L 1399>
        var_68 = wp::div(var_65, var_58);
        _epa_support_0(var_pt, var_60, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_68, var_69, var_70);
        // w = pt.vert[2 * wi] - pt.vert[2 * wi + 1]                                          <L 1400>
        var_71 = &((var_pt).vert);
        var_73 = wp::mul(var_72, var_60);
        var_74 = wp::load(var_71);
        var_75 = wp::address(var_74, var_73);
        var_76 = &((var_pt).vert);
        var_78 = wp::mul(var_77, var_60);
        var_80 = wp::add(var_78, var_79);
        var_81 = wp::load(var_76);
        var_82 = wp::address(var_81, var_80);
        var_85 = wp::load(var_75, var_74, var_84);
        var_87 = wp::load(var_82, var_81, var_86);
        var_83 = wp::sub(var_85, var_87);
        // geom1.index = i1                                                                   <L 1401>
        var_geom1.index = var_69;
        // geom2.index = i2                                                                   <L 1402>
        var_geom2.index = var_70;
        // pt.nvert += 1                                                                      <L 1403>
        var_88 = &((var_pt).nvert);
        var_91 = wp::load(var_88);
        var_90 = wp::add(var_91, var_89);
        var_pt.nvert = var_90;
        // upper_k = wp.dot(face_pr, w) / lower                                               <L 1406>
        var_92 = wp::dot(var_65, var_83);
        var_93 = wp::div(var_92, var_58);
        // if upper_k < upper:                                                                <L 1407>
        var_94 = (var_93 < var_1);
        if (var_94) {
            // upper = upper_k                                                                <L 1408>
            var_95 = wp::copy(var_93);
            // upper2 = upper * upper                                                         <L 1409>
            var_96 = wp::mul(var_95, var_95);
        }
        var_97 = wp::where(var_94, var_95, var_1);
        var_98 = wp::where(var_94, var_96, var_2);
        // if upper - lower < epsilon:                                                        <L 1411>
        var_99 = wp::sub(var_97, var_58);
        var_100 = (var_99 < var_8);
        if (var_100) {
            // break                                                                          <L 1412>
            wp::assign(var_1, var_97);
            wp::assign(var_2, var_98);
            wp::assign(var_4, var_56);
            wp::assign(var_6, var_57);
            goto end_for_0;
        }
        var_101 = wp::where(var_100, var_1, var_97);
        var_102 = wp::where(var_100, var_2, var_98);
        var_103 = wp::where(var_100, var_4, var_56);
        var_104 = wp::where(var_100, var_6, var_57);
        // if is_discrete:                                                                    <L 1415>
        var_105 = wp::copy(var_is_discrete);
        if (var_105) {
            // found_repeated = bool(False)                                                   <L 1416>
            var_107 = bool(var_106);
            // for i in range(pt.nvert - 1):                                                  <L 1417>
            var_108 = &((var_pt).nvert);
            var_111 = wp::load(var_108);
            var_110 = wp::sub(var_111, var_109);
            var_112 = wp::range(var_110);
            start_for_4:;
                if (iter_cmp(var_112) == 0) goto end_for_4;
                var_113 = wp::iter_next(var_112);
                // if pt.vert_index[2 * i] == pt.vert_index[2 * wi] and pt.vert_index[2 * i + 1] == pt.vert_index[2 * wi + 1]:       <L 1418>
                var_115 = &((var_pt).vert_index);
                var_117 = wp::mul(var_116, var_113);
                var_118 = wp::load(var_115);
                var_119 = wp::address(var_118, var_117);
                var_120 = &((var_pt).vert_index);
                var_122 = wp::mul(var_121, var_60);
                var_123 = wp::load(var_120);
                var_124 = wp::address(var_123, var_122);
                var_127 = wp::load(var_119, var_118, var_126);
                var_129 = wp::load(var_124, var_123, var_128);
                var_125 = (var_127 == var_129);
                var_114 = var_125;
                if (var_114) {
                    var_130 = &((var_pt).vert_index);
                    var_132 = wp::mul(var_131, var_113);
                    var_134 = wp::add(var_132, var_133);
                    var_135 = wp::load(var_130);
                    var_136 = wp::address(var_135, var_134);
                    var_137 = &((var_pt).vert_index);
                    var_139 = wp::mul(var_138, var_60);
                    var_141 = wp::add(var_139, var_140);
                    var_142 = wp::load(var_137);
                    var_143 = wp::address(var_142, var_141);
                    var_146 = wp::load(var_136, var_135, var_145);
                    var_148 = wp::load(var_143, var_142, var_147);
                    var_144 = (var_146 == var_148);
                    var_114 = var_114 && var_144;
                }
                if (var_114) {
                    // found_repeated = True                                                  <L 1419>
                    // break                                                                  <L 1420>
                    wp::assign(var_107, var_149);
                    goto end_for_4;
                }
                goto start_for_4;
            end_for_4:;
            // if found_repeated:                                                             <L 1421>
            var_150 = wp::copy(var_107);
            if (var_150) {
                // break                                                                      <L 1422>
                wp::assign(var_1, var_101);
                wp::assign(var_2, var_102);
                wp::assign(var_4, var_103);
                wp::assign(var_6, var_104);
                goto end_for_0;
            }
            var_151 = wp::where(var_150, var_1, var_101);
            var_152 = wp::where(var_150, var_2, var_102);
            var_153 = wp::where(var_150, var_4, var_103);
            var_154 = wp::where(var_150, var_6, var_104);
        }
        var_155 = wp::where(var_105, var_151, var_101);
        var_156 = wp::where(var_105, var_152, var_102);
        var_157 = wp::where(var_105, var_153, var_103);
        var_158 = wp::where(var_105, var_154, var_104);
        var_159 = wp::where(var_105, var_113, var_23);
        // nvalid -= 1                                                                        <L 1424>
        var_161 = wp::sub(var_10, var_160);
        // pt.face[idx] = _delete_face(pt.face[idx])                                          <L 1425>
        var_162 = &((var_pt).face);
        var_163 = wp::load(var_162);
        var_164 = wp::address(var_163, var_157);
        var_167 = wp::load(var_164, var_163, var_166);
        var_165 = _delete_face_0(var_167);
        var_168 = &((var_pt).face);
        var_169 = wp::load(var_168);
        wp::array_store(var_169, var_157, var_165);
        // face = _get_face_verts(pt.face[idx])                                               <L 1426>
        var_170 = &((var_pt).face);
        var_171 = wp::load(var_170);
        var_172 = wp::address(var_171, var_157);
        var_175 = wp::load(var_172, var_171, var_174);
        var_173 = _get_face_verts_0(var_175);
        // pt.nhorizon = _add_edge(pt, face[0], face[1])                                      <L 1427>
        var_177 = wp::extract(var_173, var_176);
        var_179 = wp::extract(var_173, var_178);
        var_180 = _add_edge_0(var_pt, var_177, var_179);
        var_pt.nhorizon = var_180;
        // pt.nhorizon = _add_edge(pt, face[1], face[2])                                      <L 1428>
        var_182 = wp::extract(var_173, var_181);
        var_184 = wp::extract(var_173, var_183);
        var_185 = _add_edge_0(var_pt, var_182, var_184);
        var_pt.nhorizon = var_185;
        // pt.nhorizon = _add_edge(pt, face[2], face[0])                                      <L 1429>
        var_187 = wp::extract(var_173, var_186);
        var_189 = wp::extract(var_173, var_188);
        var_190 = _add_edge_0(var_pt, var_187, var_189);
        var_pt.nhorizon = var_190;
        // if pt.nhorizon == -1:                                                              <L 1430>
        var_191 = &((var_pt).nhorizon);
        var_194 = wp::load(var_191);
        var_193 = (var_194 == var_192);
        if (var_193) {
            // if warn_overflow:                                                              <L 1431>
            var_195 = wp::copy(var_warn_overflow);
            if (var_195) {
                // wp.printf(                                                                 <L 1432>
                // "Warning: EPA horizon = %d isn't large enough.\n"                          <L 1433>
                // pt.horizon.shape[0],                                                       <L 1435>
                var_197 = &((var_pt).horizon);
                var_198 = &(var_197->shape);
                var_201 = wp::load(var_198);
                var_200 = wp::extract(var_201, var_199);
                printf(var_196, var_200);
            }
            // wp.atomic_or(overflow_out, worldid, OverflowType.EPA_HORIZON)                  <L 1437>
            var_204 = wp::atomic_or(var_overflow_out, var_worldid, var_203);
            // idx = -1                                                                       <L 1438>
            // break                                                                          <L 1439>
            wp::assign(var_1, var_155);
            wp::assign(var_2, var_156);
            wp::assign(var_4, var_205);
            wp::assign(var_6, var_158);
            wp::assign(var_10, var_161);
            goto end_for_0;
        }
        var_206 = wp::where(var_193, var_1, var_155);
        var_207 = wp::where(var_193, var_2, var_156);
        var_208 = wp::where(var_193, var_4, var_157);
        var_209 = wp::where(var_193, var_6, var_158);
        var_210 = wp::where(var_193, var_10, var_161);
        // for i in range(pt.nface):                                                          <L 1442>
        var_211 = &((var_pt).nface);
        var_213 = wp::load(var_211);
        var_212 = wp::range(var_213);
        start_for_6:;
            if (iter_cmp(var_212) == 0) goto end_for_6;
            var_214 = wp::iter_next(var_212);
            // if _is_face_deleted(pt.face[i]):                                               <L 1443>
            var_215 = &((var_pt).face);
            var_216 = wp::load(var_215);
            var_217 = wp::address(var_216, var_214);
            var_220 = wp::load(var_217, var_216, var_219);
            var_218 = _is_face_deleted_0(var_220);
            if (var_218) {
                // continue                                                                   <L 1444>
                goto start_for_6;
            }
            // if wp.dot(pt.face_pr[i], w) - pt.face_norm2[i] > 1e-10:                        <L 1446>
            var_221 = &((var_pt).face_pr);
            var_222 = wp::load(var_221);
            var_223 = wp::address(var_222, var_214);
            var_226 = wp::load(var_223, var_222, var_225);
            var_224 = wp::dot(var_226, var_83);
            var_227 = &((var_pt).face_norm2);
            var_228 = wp::load(var_227);
            var_229 = wp::address(var_228, var_214);
            var_232 = wp::load(var_229, var_228, var_231);
            var_230 = wp::sub(var_224, var_232);
            var_234 = (var_230 > var_233);
            if (var_234) {
                // nvalid = wp.where(_is_invalid_face(pt.face[i]), nvalid, nvalid - 1)        <L 1447>
                var_235 = &((var_pt).face);
                var_236 = wp::load(var_235);
                var_237 = wp::address(var_236, var_214);
                var_240 = wp::load(var_237, var_236, var_239);
                var_238 = _is_invalid_face_0(var_240);
                var_242 = wp::sub(var_210, var_241);
                var_243 = wp::where(var_238, var_210, var_242);
                // pt.face[i] = _delete_face(pt.face[i])                                      <L 1448>
                var_244 = &((var_pt).face);
                var_245 = wp::load(var_244);
                var_246 = wp::address(var_245, var_214);
                var_249 = wp::load(var_246, var_245, var_248);
                var_247 = _delete_face_0(var_249);
                var_250 = &((var_pt).face);
                var_251 = wp::load(var_250);
                wp::array_store(var_251, var_214, var_247);
                // face = _get_face_verts(pt.face[i])                                         <L 1449>
                var_252 = &((var_pt).face);
                var_253 = wp::load(var_252);
                var_254 = wp::address(var_253, var_214);
                var_257 = wp::load(var_254, var_253, var_256);
                var_255 = _get_face_verts_0(var_257);
                // pt.nhorizon = _add_edge(pt, face[0], face[1])                              <L 1450>
                var_259 = wp::extract(var_255, var_258);
                var_261 = wp::extract(var_255, var_260);
                var_262 = _add_edge_0(var_pt, var_259, var_261);
                var_pt.nhorizon = var_262;
                // pt.nhorizon = _add_edge(pt, face[1], face[2])                              <L 1451>
                var_264 = wp::extract(var_255, var_263);
                var_266 = wp::extract(var_255, var_265);
                var_267 = _add_edge_0(var_pt, var_264, var_266);
                var_pt.nhorizon = var_267;
                // pt.nhorizon = _add_edge(pt, face[2], face[0])                              <L 1452>
                var_269 = wp::extract(var_255, var_268);
                var_271 = wp::extract(var_255, var_270);
                var_272 = _add_edge_0(var_pt, var_269, var_271);
                var_pt.nhorizon = var_272;
                // if pt.nhorizon == -1:                                                      <L 1453>
                var_273 = &((var_pt).nhorizon);
                var_276 = wp::load(var_273);
                var_275 = (var_276 == var_274);
                if (var_275) {
                    // if warn_overflow:                                                      <L 1454>
                    var_277 = wp::copy(var_warn_overflow);
                    if (var_277) {
                        // wp.printf(                                                         <L 1455>
                        // "Warning: EPA horizon = %d isn't large enough.\n"                  <L 1456>
                        // pt.horizon.shape[0],                                               <L 1458>
                        var_279 = &((var_pt).horizon);
                        var_280 = &(var_279->shape);
                        var_283 = wp::load(var_280);
                        var_282 = wp::extract(var_283, var_281);
                        printf(var_278, var_282);
                    }
                    // wp.atomic_or(overflow_out, worldid, OverflowType.EPA_HORIZON)          <L 1460>
                    var_286 = wp::atomic_or(var_overflow_out, var_worldid, var_285);
                    // idx = -1                                                               <L 1461>
                    // break                                                                  <L 1462>
                    wp::assign(var_208, var_287);
                    wp::assign(var_210, var_243);
                    wp::assign(var_173, var_255);
                    goto end_for_6;
                }
                var_288 = wp::where(var_275, var_210, var_243);
                var_289 = wp::where(var_275, var_173, var_255);
            }
            var_290 = wp::where(var_234, var_288, var_210);
            var_291 = wp::where(var_234, var_289, var_173);
            wp::assign(var_210, var_290);
            wp::assign(var_173, var_291);
            goto start_for_6;
        end_for_6:;
        // for i in range(pt.nhorizon):                                                       <L 1465>
        var_292 = &((var_pt).nhorizon);
        var_294 = wp::load(var_292);
        var_293 = wp::range(var_294);
        start_for_8:;
            if (iter_cmp(var_293) == 0) goto end_for_8;
            var_295 = wp::iter_next(var_293);
            // edge = _get_edge(pt.horizon[i])                                                <L 1466>
            var_296 = &((var_pt).horizon);
            var_297 = wp::load(var_296);
            var_298 = wp::address(var_297, var_295);
            var_301 = wp::load(var_298, var_297, var_300);
            var_299 = _get_edge_0(var_301);
            // dist2 = _attach_face(pt, pt.nface, wi, edge[0], edge[1])                       <L 1467>
            var_302 = &((var_pt).nface);
            var_304 = wp::extract(var_299, var_303);
            var_306 = wp::extract(var_299, var_305);
            var_308 = wp::load(var_302);
            var_307 = _attach_face_0(var_pt, var_308, var_60, var_304, var_306);
            // if dist2 == 0.0:                                                               <L 1468>
            var_310 = (var_307 == var_309);
            if (var_310) {
                // idx = -1                                                                   <L 1469>
                // break                                                                      <L 1470>
                wp::assign(var_208, var_311);
                goto end_for_8;
            }
            // pt.nface += 1                                                                  <L 1472>
            var_312 = &((var_pt).nface);
            var_315 = wp::load(var_312);
            var_314 = wp::add(var_315, var_313);
            var_pt.nface = var_314;
            // if dist2 >= lower2 and dist2 <= upper2:                                        <L 1474>
            var_317 = (var_307 >= var_19);
            var_316 = var_317;
            if (var_316) {
                var_318 = (var_307 <= var_207);
                var_316 = var_316 && var_318;
            }
            if (var_316) {
                // nvalid += 1                                                                <L 1475>
                var_320 = wp::add(var_210, var_319);
            }
            else {
                // pt.face[pt.nface - 1] = _invalidate_face(pt.face[pt.nface - 1])            <L 1477>
                var_321 = &((var_pt).face);
                var_322 = &((var_pt).nface);
                var_325 = wp::load(var_322);
                var_324 = wp::sub(var_325, var_323);
                var_326 = wp::load(var_321);
                var_327 = wp::address(var_326, var_324);
                var_330 = wp::load(var_327, var_326, var_329);
                var_328 = _invalidate_face_0(var_330);
                var_331 = &((var_pt).face);
                var_332 = &((var_pt).nface);
                var_335 = wp::load(var_332);
                var_334 = wp::sub(var_335, var_333);
                var_336 = wp::load(var_331);
                wp::array_store(var_336, var_334, var_328);
            }
            var_337 = wp::where(var_316, var_320, var_210);
            wp::assign(var_210, var_337);
            goto start_for_8;
        end_for_8:;
        // if nvalid == 0 or idx == -1:                                                       <L 1480>
        var_340 = (var_210 == var_339);
        var_338 = var_340;
        if (!var_338) {
            var_342 = (var_208 == var_341);
            var_338 = var_338 || var_342;
        }
        if (var_338) {
            // break                                                                          <L 1481>
            wp::assign(var_1, var_206);
            wp::assign(var_2, var_207);
            wp::assign(var_4, var_208);
            wp::assign(var_6, var_209);
            wp::assign(var_10, var_210);
            goto end_for_0;
        }
        var_343 = wp::where(var_338, var_1, var_206);
        var_344 = wp::where(var_338, var_2, var_207);
        var_345 = wp::where(var_338, var_4, var_208);
        var_346 = wp::where(var_338, var_6, var_209);
        var_347 = wp::where(var_338, var_10, var_210);
        // pt.nhorizon = 0                                                                    <L 1484>
        var_pt.nhorizon = var_348;
        wp::assign(var_1, var_343);
        wp::assign(var_2, var_344);
        wp::assign(var_4, var_345);
        wp::assign(var_6, var_346);
        wp::assign(var_10, var_347);
        goto start_for_0;
    end_for_0:;
    // if idx > -1:                                                                           <L 1487>
    var_350 = (var_4 > var_349);
    if (var_350) {
        // x1, x2, dist = _epa_witness(pt, geom1, geom2, geomtype1, geomtype2, idx)           <L 1488>
        _epa_witness_0(var_pt, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_4, var_351, var_352, var_353);
        // return dist, x1, x2, idx                                                           <L 1489>
        ret_0 = var_353;
        ret_1 = var_351;
        ret_2 = var_352;
        ret_3 = var_4;
        return;
    }
    // return 0.0, wp.vec3(), wp.vec3(), -1                                                   <L 1490>
    var_355 = wp::vec_t<3, wp::float32>();
    var_356 = wp::vec_t<3, wp::float32>();
    ret_0 = var_354;
    ret_1 = var_355;
    ret_2 = var_356;
    ret_3 = var_357;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2713
static void epa_phase_0(
    wp::float32 var_tolerance,
    wp::int32 var_epa_iterations,
    GJKResult_8184e255 var_result,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::array_t<wp::vec_t<3, wp::float32>> var_vert,
    wp::array_t<wp::int32> var_vert_index,
    wp::array_t<wp::int32> var_face,
    wp::array_t<wp::vec_t<3, wp::float32>> var_face_pr,
    wp::array_t<wp::float32> var_face_norm2,
    wp::array_t<wp::int32> var_horizon,
    bool var_warn_overflow,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> var_overflow_out,
    wp::float32 & ret_0,
    wp::int32 & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::int32 & ret_4)
{
    //---------
    // primal vars
    Polytope_10582b13 var_0;
    const wp::int32 var_1 = 0;
    const wp::int32 var_2 = 0;
    const wp::int32 var_3 = 0;
    wp::int32* var_4;
    const wp::int32 var_5 = 2;
    bool var_6;
    wp::int32 var_7;
    wp::mat_t<4, 3, wp::float32>* var_8;
    wp::mat_t<4, 3, wp::float32>* var_9;
    wp::mat_t<4, 3, wp::float32>* var_10;
    wp::vec_t<4, wp::int32>* var_11;
    wp::vec_t<4, wp::int32>* var_12;
    Polytope_10582b13 var_13;
    GJKResult_8184e255 var_14;
    wp::mat_t<4, 3, wp::float32> var_15;
    wp::mat_t<4, 3, wp::float32> var_16;
    wp::mat_t<4, 3, wp::float32> var_17;
    wp::vec_t<4, wp::int32> var_18;
    wp::vec_t<4, wp::int32> var_19;
    wp::int32* var_20;
    const wp::int32 var_21 = -1;
    bool var_22;
    wp::int32 var_23;
    wp::mat_t<4, 3, wp::float32>* var_24;
    wp::mat_t<4, 3, wp::float32> var_25;
    wp::mat_t<4, 3, wp::float32> var_26;
    wp::mat_t<4, 3, wp::float32>* var_27;
    wp::mat_t<4, 3, wp::float32> var_28;
    wp::mat_t<4, 3, wp::float32> var_29;
    wp::mat_t<4, 3, wp::float32>* var_30;
    wp::mat_t<4, 3, wp::float32> var_31;
    wp::mat_t<4, 3, wp::float32> var_32;
    wp::vec_t<4, wp::int32>* var_33;
    wp::vec_t<4, wp::int32> var_34;
    wp::vec_t<4, wp::int32> var_35;
    wp::vec_t<4, wp::int32>* var_36;
    wp::vec_t<4, wp::int32> var_37;
    wp::vec_t<4, wp::int32> var_38;
    const wp::int32 var_39 = 3;
    wp::int32* var_40;
    const wp::int32 var_41 = 4;
    bool var_42;
    wp::int32 var_43;
    wp::mat_t<4, 3, wp::float32>* var_44;
    wp::mat_t<4, 3, wp::float32>* var_45;
    wp::mat_t<4, 3, wp::float32>* var_46;
    wp::vec_t<4, wp::int32>* var_47;
    wp::vec_t<4, wp::int32>* var_48;
    Polytope_10582b13 var_49;
    GJKResult_8184e255 var_50;
    wp::mat_t<4, 3, wp::float32> var_51;
    wp::mat_t<4, 3, wp::float32> var_52;
    wp::mat_t<4, 3, wp::float32> var_53;
    wp::vec_t<4, wp::int32> var_54;
    wp::vec_t<4, wp::int32> var_55;
    wp::int32* var_56;
    const wp::int32 var_57 = -1;
    bool var_58;
    wp::int32 var_59;
    wp::mat_t<4, 3, wp::float32>* var_60;
    wp::mat_t<4, 3, wp::float32> var_61;
    wp::mat_t<4, 3, wp::float32> var_62;
    wp::mat_t<4, 3, wp::float32>* var_63;
    wp::mat_t<4, 3, wp::float32> var_64;
    wp::mat_t<4, 3, wp::float32> var_65;
    wp::mat_t<4, 3, wp::float32>* var_66;
    wp::mat_t<4, 3, wp::float32> var_67;
    wp::mat_t<4, 3, wp::float32> var_68;
    wp::vec_t<4, wp::int32>* var_69;
    wp::vec_t<4, wp::int32> var_70;
    wp::vec_t<4, wp::int32> var_71;
    wp::vec_t<4, wp::int32>* var_72;
    wp::vec_t<4, wp::int32> var_73;
    wp::vec_t<4, wp::int32> var_74;
    const wp::int32 var_75 = 3;
    Polytope_10582b13 var_76;
    Polytope_10582b13 var_77;
    GJKResult_8184e255 var_78;
    wp::int32* var_79;
    const wp::int32 var_80 = 3;
    bool var_81;
    wp::int32 var_82;
    wp::float32* var_83;
    wp::mat_t<4, 3, wp::float32>* var_84;
    wp::mat_t<4, 3, wp::float32>* var_85;
    wp::mat_t<4, 3, wp::float32>* var_86;
    wp::vec_t<4, wp::int32>* var_87;
    wp::vec_t<4, wp::int32>* var_88;
    Polytope_10582b13 var_89;
    wp::float32 var_90;
    wp::mat_t<4, 3, wp::float32> var_91;
    wp::mat_t<4, 3, wp::float32> var_92;
    wp::mat_t<4, 3, wp::float32> var_93;
    wp::vec_t<4, wp::int32> var_94;
    wp::vec_t<4, wp::int32> var_95;
    Polytope_10582b13 var_96;
    wp::int32* var_97;
    wp::int32 var_98;
    wp::float32* var_99;
    const wp::int32 var_100 = 1;
    wp::vec_t<3, wp::float32>* var_101;
    wp::vec_t<3, wp::float32>* var_102;
    const wp::int32 var_103 = -1;
    wp::float32 var_104;
    wp::float32 var_105;
    wp::vec_t<3, wp::float32> var_106;
    wp::vec_t<3, wp::float32> var_107;
    wp::vec_t<3, wp::float32> var_108;
    wp::vec_t<3, wp::float32> var_109;
    wp::int32 var_110;
    bool var_111;
    bool var_112;
    bool var_113;
    wp::float32* var_114;
    const wp::float32 var_115 = 0.0;
    bool var_116;
    wp::float32 var_117;
    wp::float32* var_118;
    const wp::float32 var_119 = 0.0;
    bool var_120;
    wp::float32 var_121;
    wp::float32 var_122;
    wp::vec_t<3, wp::float32> var_123;
    wp::vec_t<3, wp::float32> var_124;
    wp::int32 var_125;
    const wp::int32 var_126 = -1;
    bool var_127;
    const wp::float32 var_128 = 1e+30;
    const wp::int32 var_129 = 0;
    wp::vec_t<3, wp::float32> var_130;
    wp::vec_t<3, wp::float32> var_131;
    const wp::int32 var_132 = -1;
    bool var_133;
    bool var_134;
    const wp::int32 var_135 = -1;
    wp::int32 var_136;
    const wp::int32 var_137 = 1;
    //---------
    // forward
    // def epa_phase(                                                                         <L 2714>
    // pt = Polytope()                                                                        <L 2735>
    var_0 = Polytope_10582b13();
    // pt.nface = 0                                                                           <L 2736>
    var_0.nface = var_1;
    // pt.nvert = 0                                                                           <L 2737>
    var_0.nvert = var_2;
    // pt.nhorizon = 0                                                                        <L 2738>
    var_0.nhorizon = var_3;
    // pt.vert = vert                                                                         <L 2739>
    var_0.vert = var_vert;
    // pt.vert_index = vert_index                                                             <L 2740>
    var_0.vert_index = var_vert_index;
    // pt.face = face                                                                         <L 2741>
    var_0.face = var_face;
    // pt.face_pr = face_pr                                                                   <L 2742>
    var_0.face_pr = var_face_pr;
    // pt.face_norm2 = face_norm2                                                             <L 2743>
    var_0.face_norm2 = var_face_norm2;
    // pt.horizon = horizon                                                                   <L 2744>
    var_0.horizon = var_horizon;
    // if result.dim == 2:                                                                    <L 2746>
    var_4 = &((var_result).dim);
    var_7 = wp::load(var_4);
    var_6 = (var_7 == var_5);
    if (var_6) {
        // pt, new_result = _polytope2(                                                       <L 2747>
        // pt,                                                                                <L 2748>
        // result.simplex,                                                                    <L 2749>
        var_8 = &((var_result).simplex);
        // result.simplex1,                                                                   <L 2750>
        var_9 = &((var_result).simplex1);
        // result.simplex2,                                                                   <L 2751>
        var_10 = &((var_result).simplex2);
        // result.simplex_index1,                                                             <L 2752>
        var_11 = &((var_result).simplex_index1);
        // result.simplex_index2,                                                             <L 2753>
        var_12 = &((var_result).simplex_index2);
        // geom1,                                                                             <L 2754>
        // geom2,                                                                             <L 2755>
        // geomtype1,                                                                         <L 2756>
        // geomtype2,                                                                         <L 2757>
        var_15 = wp::load(var_8);
        var_16 = wp::load(var_9);
        var_17 = wp::load(var_10);
        var_18 = wp::load(var_11);
        var_19 = wp::load(var_12);
        _polytope2_0(var_0, var_15, var_16, var_17, var_18, var_19, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_13, var_14);
        // if pt.status == -1:                                                                <L 2759>
        var_20 = &((var_13).status);
        var_23 = wp::load(var_20);
        var_22 = (var_23 == var_21);
        if (var_22) {
            // result.simplex = new_result.simplex                                            <L 2760>
            var_24 = &((var_14).simplex);
            var_26 = wp::load(var_24);
            var_25 = wp::copy(var_26);
            var_result.simplex = var_25;
            // result.simplex1 = new_result.simplex1                                          <L 2761>
            var_27 = &((var_14).simplex1);
            var_29 = wp::load(var_27);
            var_28 = wp::copy(var_29);
            var_result.simplex1 = var_28;
            // result.simplex2 = new_result.simplex2                                          <L 2762>
            var_30 = &((var_14).simplex2);
            var_32 = wp::load(var_30);
            var_31 = wp::copy(var_32);
            var_result.simplex2 = var_31;
            // result.simplex_index1 = new_result.simplex_index1                              <L 2763>
            var_33 = &((var_14).simplex_index1);
            var_35 = wp::load(var_33);
            var_34 = wp::copy(var_35);
            var_result.simplex_index1 = var_34;
            // result.simplex_index2 = new_result.simplex_index2                              <L 2764>
            var_36 = &((var_14).simplex_index2);
            var_38 = wp::load(var_36);
            var_37 = wp::copy(var_38);
            var_result.simplex_index2 = var_37;
            // result.dim = 3                                                                 <L 2765>
            var_result.dim = var_39;
        }
    }
    else {
        // elif result.dim == 4:                                                              <L 2766>
        var_40 = &((var_result).dim);
        var_43 = wp::load(var_40);
        var_42 = (var_43 == var_41);
        if (var_42) {
            // pt, new_result = _polytope4(                                                   <L 2767>
            // pt,                                                                            <L 2768>
            // result.simplex,                                                                <L 2769>
            var_44 = &((var_result).simplex);
            // result.simplex1,                                                               <L 2770>
            var_45 = &((var_result).simplex1);
            // result.simplex2,                                                               <L 2771>
            var_46 = &((var_result).simplex2);
            // result.simplex_index1,                                                         <L 2772>
            var_47 = &((var_result).simplex_index1);
            // result.simplex_index2,                                                         <L 2773>
            var_48 = &((var_result).simplex_index2);
            var_51 = wp::load(var_44);
            var_52 = wp::load(var_45);
            var_53 = wp::load(var_46);
            var_54 = wp::load(var_47);
            var_55 = wp::load(var_48);
            _polytope4_0(var_0, var_51, var_52, var_53, var_54, var_55, var_49, var_50);
            // if pt.status == -1:                                                            <L 2775>
            var_56 = &((var_49).status);
            var_59 = wp::load(var_56);
            var_58 = (var_59 == var_57);
            if (var_58) {
                // result.simplex = new_result.simplex                                        <L 2776>
                var_60 = &((var_50).simplex);
                var_62 = wp::load(var_60);
                var_61 = wp::copy(var_62);
                var_result.simplex = var_61;
                // result.simplex1 = new_result.simplex1                                      <L 2777>
                var_63 = &((var_50).simplex1);
                var_65 = wp::load(var_63);
                var_64 = wp::copy(var_65);
                var_result.simplex1 = var_64;
                // result.simplex2 = new_result.simplex2                                      <L 2778>
                var_66 = &((var_50).simplex2);
                var_68 = wp::load(var_66);
                var_67 = wp::copy(var_68);
                var_result.simplex2 = var_67;
                // result.simplex_index1 = new_result.simplex_index1                          <L 2779>
                var_69 = &((var_50).simplex_index1);
                var_71 = wp::load(var_69);
                var_70 = wp::copy(var_71);
                var_result.simplex_index1 = var_70;
                // result.simplex_index2 = new_result.simplex_index2                          <L 2780>
                var_72 = &((var_50).simplex_index2);
                var_74 = wp::load(var_72);
                var_73 = wp::copy(var_74);
                var_result.simplex_index2 = var_73;
                // result.dim = 3                                                             <L 2781>
                var_result.dim = var_75;
            }
        }
        var_76 = wp::where(var_42, var_49, var_0);
    }
    var_77 = wp::where(var_6, var_13, var_76);
    var_78 = wp::where(var_6, var_14, var_50);
    // if result.dim == 3:                                                                    <L 2784>
    var_79 = &((var_result).dim);
    var_82 = wp::load(var_79);
    var_81 = (var_82 == var_80);
    if (var_81) {
        // pt = _polytope3(                                                                   <L 2785>
        // pt,                                                                                <L 2786>
        // result.dist,                                                                       <L 2787>
        var_83 = &((var_result).dist);
        // result.simplex,                                                                    <L 2788>
        var_84 = &((var_result).simplex);
        // result.simplex1,                                                                   <L 2789>
        var_85 = &((var_result).simplex1);
        // result.simplex2,                                                                   <L 2790>
        var_86 = &((var_result).simplex2);
        // result.simplex_index1,                                                             <L 2791>
        var_87 = &((var_result).simplex_index1);
        // result.simplex_index2,                                                             <L 2792>
        var_88 = &((var_result).simplex_index2);
        // geom1,                                                                             <L 2793>
        // geom2,                                                                             <L 2794>
        // geomtype1,                                                                         <L 2795>
        // geomtype2,                                                                         <L 2796>
        var_90 = wp::load(var_83);
        var_91 = wp::load(var_84);
        var_92 = wp::load(var_85);
        var_93 = wp::load(var_86);
        var_94 = wp::load(var_87);
        var_95 = wp::load(var_88);
        var_89 = _polytope3_0(var_77, var_90, var_91, var_92, var_93, var_94, var_95, var_geom1, var_geom2, var_geomtype1, var_geomtype2);
    }
    var_96 = wp::where(var_81, var_89, var_77);
    // if pt.status:                                                                          <L 2800>
    var_97 = &((var_96).status);
    var_98 = wp::load(var_97);
    if (var_98) {
        // return result.dist, 1, result.x1, result.x2, -1                                    <L 2801>
        var_99 = &((var_result).dist);
        var_101 = &((var_result).x1);
        var_102 = &((var_result).x2);
        var_105 = wp::load(var_99);
        var_104 = wp::copy(var_105);
        var_107 = wp::load(var_101);
        var_106 = wp::copy(var_107);
        var_109 = wp::load(var_102);
        var_108 = wp::copy(var_109);
        ret_0 = var_104;
        ret_1 = var_100;
        ret_2 = var_106;
        ret_3 = var_108;
        ret_4 = var_103;
        return;
    }
    var_110 = wp::load(var_97);
    // is_discrete = _discrete_geoms(geomtype1, geomtype2) and (geom1.margin == 0.0 and geom2.margin == 0.0)       <L 2803>
    var_112 = _discrete_geoms_0(var_geomtype1, var_geomtype2);
    var_111 = var_112;
    if (var_111) {
        var_114 = &((var_geom1).margin);
        var_117 = wp::load(var_114);
        var_116 = (var_117 == var_115);
        var_113 = var_116;
        if (var_113) {
            var_118 = &((var_geom2).margin);
            var_121 = wp::load(var_118);
            var_120 = (var_121 == var_119);
            var_113 = var_113 && var_120;
        }
        var_111 = var_111 && var_113;
    }
    // dist, x1, x2, idx = _epa(                                                              <L 2804>
    // tolerance, epa_iterations, pt, geom1, geom2, geomtype1, geomtype2, is_discrete, warn_overflow, worldid, overflow_out       <L 2805>
    _epa_0(var_tolerance, var_epa_iterations, var_96, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_111, var_warn_overflow, var_worldid, var_overflow_out, var_122, var_123, var_124, var_125);
    // if idx == -1:                                                                          <L 2807>
    var_127 = (var_125 == var_126);
    if (var_127) {
        // return FLOAT_MAX, 0, wp.vec3(), wp.vec3(), -1                                      <L 2808>
        var_130 = wp::vec_t<3, wp::float32>();
        var_131 = wp::vec_t<3, wp::float32>();
        ret_0 = var_128;
        ret_1 = var_129;
        ret_2 = var_130;
        ret_3 = var_131;
        ret_4 = var_132;
        return;
    }
    // if not _supports_multiccd(geom1, geom2, geomtype1, geomtype2):                         <L 2810>
    var_133 = _supports_multiccd_0(var_geom1, var_geom2, var_geomtype1, var_geomtype2);
    var_134 = wp::unot(var_133);
    if (var_134) {
        // idx = -1                                                                           <L 2811>
    }
    var_136 = wp::where(var_134, var_135, var_125);
    // return dist, 1, x1, x2, idx                                                            <L 2813>
    ret_0 = var_122;
    ret_1 = var_137;
    ret_2 = var_123;
    ret_3 = var_124;
    ret_4 = var_136;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2816
static void ccd_0(
    wp::float32 var_tolerance,
    wp::float32 var_cutoff,
    wp::int32 var_gjk_iterations,
    wp::int32 var_epa_iterations,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::vec_t<3, wp::float32> var_x_1,
    wp::vec_t<3, wp::float32> var_x_2,
    wp::array_t<wp::vec_t<3, wp::float32>> var_vert,
    wp::array_t<wp::int32> var_vert_index,
    wp::array_t<wp::int32> var_face,
    wp::array_t<wp::vec_t<3, wp::float32>> var_face_pr,
    wp::array_t<wp::float32> var_face_norm2,
    wp::array_t<wp::int32> var_horizon,
    bool var_warn_overflow,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> var_overflow_out,
    wp::float32 & ret_0,
    wp::int32 & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::int32 & ret_4)
{
    //---------
    // primal vars
    bool var_0;
    wp::float32 var_1;
    wp::int32 var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    GJKResult_8184e255 var_5;
    Geom_4022bfa7 var_6;
    Geom_4022bfa7 var_7;
    bool var_8;
    const wp::int32 var_9 = -1;
    bool var_10;
    const wp::float32 var_11 = 0.0;
    bool var_12;
    wp::int32* var_13;
    const wp::int32 var_14 = 0;
    bool var_15;
    wp::int32 var_16;
    bool var_17;
    wp::int32 var_18;
    wp::int32 var_19;
    wp::float32 var_20;
    wp::int32 var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::int32 var_24;
    //---------
    // forward
    // def ccd(                                                                               <L 2817>
    // needs_epa, dist, ncontact, x1, x2, result, geom1, geom2 = gjk_phase(                   <L 2841>
    // tolerance, cutoff, gjk_iterations, geom1, geom2, geomtype1, geomtype2, x_1, x_2        <L 2842>
    gjk_phase_0(var_tolerance, var_cutoff, var_gjk_iterations, var_geom1, var_geom2, var_geomtype1, var_geomtype2, var_x_1, var_x_2, var_0, var_1, var_2, var_3, var_4, var_5, var_6, var_7);
    // if not needs_epa:                                                                      <L 2844>
    var_8 = wp::unot(var_0);
    if (var_8) {
        // idx = -1                                                                           <L 2845>
        // if dist < 0.0 and result.dim > 0 and _supports_multiccd(geom1, geom2, geomtype1, geomtype2):       <L 2846>
        var_12 = (var_1 < var_11);
        var_10 = var_12;
        if (var_10) {
            var_13 = &((var_5).dim);
            var_16 = wp::load(var_13);
            var_15 = (var_16 > var_14);
            var_10 = var_10 && var_15;
        }
        if (var_10) {
            var_17 = _supports_multiccd_0(var_6, var_7, var_geomtype1, var_geomtype2);
            var_10 = var_10 && var_17;
        }
        if (var_10) {
            // idx = _gjk_simplex_to_epa(result, vert, vert_index, face)                      <L 2847>
            var_18 = _gjk_simplex_to_epa_0(var_5, var_vert, var_vert_index, var_face);
        }
        var_19 = wp::where(var_10, var_18, var_9);
        // return dist, ncontact, x1, x2, idx                                                 <L 2848>
        ret_0 = var_1;
        ret_1 = var_2;
        ret_2 = var_3;
        ret_3 = var_4;
        ret_4 = var_19;
        return;
    }
    // return epa_phase(                                                                      <L 2849>
    // tolerance,                                                                             <L 2850>
    // epa_iterations,                                                                        <L 2851>
    // result,                                                                                <L 2852>
    // geom1,                                                                                 <L 2853>
    // geom2,                                                                                 <L 2854>
    // geomtype1,                                                                             <L 2855>
    // geomtype2,                                                                             <L 2856>
    // vert,                                                                                  <L 2857>
    // vert_index,                                                                            <L 2858>
    // face,                                                                                  <L 2859>
    // face_pr,                                                                               <L 2860>
    // face_norm2,                                                                            <L 2861>
    // horizon,                                                                               <L 2862>
    // warn_overflow,                                                                         <L 2863>
    // worldid,                                                                               <L 2864>
    // overflow_out,                                                                          <L 2865>
    epa_phase_0(var_tolerance, var_epa_iterations, var_5, var_6, var_7, var_geomtype1, var_geomtype2, var_vert, var_vert_index, var_face, var_face_pr, var_face_norm2, var_horizon, var_warn_overflow, var_worldid, var_overflow_out, var_20, var_21, var_22, var_23, var_24);
    ret_0 = var_20;
    ret_1 = var_21;
    ret_2 = var_22;
    ret_3 = var_23;
    ret_4 = var_24;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:247
static void orthogonals_0(
    wp::vec_t<3, wp::float32> var_a,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    const wp::float32 var_1 = 1.0;
    const wp::float32 var_2 = 0.0;
    wp::vec_t<3, wp::float32> var_3;
    const wp::float32 var_4 = 0.0;
    const wp::float32 var_5 = 0.0;
    const wp::float32 var_6 = 1.0;
    wp::vec_t<3, wp::float32> var_7;
    bool var_8;
    const wp::float32 var_9 = -0.5;
    const wp::int32 var_10 = 1;
    wp::float32 var_11;
    bool var_12;
    const wp::int32 var_13 = 1;
    wp::float32 var_14;
    const wp::float32 var_15 = 0.5;
    bool var_16;
    wp::vec_t<3, wp::float32> var_17;
    wp::float32 var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::vec_t<3, wp::float32> var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::float32 var_22;
    const wp::float32 var_23 = 0.0;
    bool var_24;
    const wp::float32 var_25 = 0.0;
    const wp::float32 var_26 = 0.0;
    const wp::float32 var_27 = 0.0;
    wp::vec_t<3, wp::float32> var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::vec_t<3, wp::float32> var_30;
    //---------
    // forward
    // def orthogonals(a: wp.vec3):                                                           <L 248>
    // y = wp.vec3(0.0, 1.0, 0.0)                                                             <L 249>
    var_3 = wp::vec_t<3, wp::float32>(var_0, var_1, var_2);
    // z = wp.vec3(0.0, 0.0, 1.0)                                                             <L 250>
    var_7 = wp::vec_t<3, wp::float32>(var_4, var_5, var_6);
    // b = wp.where((-0.5 < a[1]) and (a[1] < 0.5), y, z)                                     <L 251>
    var_11 = wp::extract(var_a, var_10);
    var_12 = (var_9 < var_11);
    var_8 = var_12;
    if (var_8) {
        var_14 = wp::extract(var_a, var_13);
        var_16 = (var_14 < var_15);
        var_8 = var_8 && var_16;
    }
    var_17 = wp::where(var_8, var_3, var_7);
    // b = b - a * wp.dot(a, b)                                                               <L 252>
    var_18 = wp::dot(var_a, var_17);
    var_19 = wp::mul(var_a, var_18);
    var_20 = wp::sub(var_17, var_19);
    // b = wp.normalize(b)                                                                    <L 253>
    var_21 = wp::normalize(var_20);
    // if wp.length(a) == 0.0:                                                                <L 254>
    var_22 = wp::length(var_a);
    var_24 = (var_22 == var_23);
    if (var_24) {
        // b = wp.vec3(0.0, 0.0, 0.0)                                                         <L 255>
        var_28 = wp::vec_t<3, wp::float32>(var_25, var_26, var_27);
    }
    var_29 = wp::where(var_24, var_28, var_21);
    // c = wp.cross(a, b)                                                                     <L 256>
    var_30 = wp::cross(var_a, var_29);
    // return b, c                                                                            <L 258>
    ret_0 = var_29;
    ret_1 = var_30;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:291
static wp::mat_t<3, 3, wp::float32> make_frame_0(
    wp::vec_t<3, wp::float32> var_a)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    const wp::int32 var_3 = 0;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    const wp::int32 var_7 = 2;
    wp::float32 var_8;
    const wp::int32 var_9 = 0;
    wp::float32 var_10;
    const wp::int32 var_11 = 1;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    const wp::int32 var_15 = 0;
    wp::float32 var_16;
    const wp::int32 var_17 = 1;
    wp::float32 var_18;
    const wp::int32 var_19 = 2;
    wp::float32 var_20;
    wp::mat_t<3, 3, wp::float32> var_21;
    //---------
    // forward
    // def make_frame(a: wp.vec3):                                                            <L 292>
    // a = wp.normalize(a)                                                                    <L 293>
    var_0 = wp::normalize(var_a);
    // b, c = orthogonals(a)                                                                  <L 294>
    orthogonals_0(var_0, var_1, var_2);
    // return wp.mat33(                                                                       <L 297>
    // a.x, a.y, a.z,                                                                         <L 298>
    var_4 = wp::extract(var_0, var_3);
    var_6 = wp::extract(var_0, var_5);
    var_8 = wp::extract(var_0, var_7);
    // b.x, b.y, b.z,                                                                         <L 299>
    var_10 = wp::extract(var_1, var_9);
    var_12 = wp::extract(var_1, var_11);
    var_14 = wp::extract(var_1, var_13);
    // c.x, c.y, c.z                                                                          <L 300>
    var_16 = wp::extract(var_2, var_15);
    var_18 = wp::extract(var_2, var_17);
    var_20 = wp::extract(var_2, var_19);
    var_21 = wp::mat_t<3, 3, wp::float32>(var_4, var_6, var_8, var_10, var_12, var_14, var_16, var_18, var_20);
    return var_21;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:213
static wp::int32 write_contact_0(
    wp::int32 var_naconmax_in,
    wp::int32 var_id_,
    wp::float32 var_dist_in,
    wp::vec_t<3, wp::float32> var_pos_in,
    wp::mat_t<3, 3, wp::float32> var_frame_in,
    wp::float32 var_margin_in,
    wp::float32 var_gap_in,
    wp::int32 var_condim_in,
    wp::vec_t<5, wp::float32> var_friction_in,
    wp::vec_t<2, wp::float32> var_solref_in,
    wp::vec_t<2, wp::float32> var_solreffriction_in,
    wp::vec_t<5, wp::float32> var_solimp_in,
    wp::float32 var_adhesion_in,
    wp::vec_t<2, wp::int32> var_geoms_in,
    wp::vec_t<2, wp::int32> var_pairid_in,
    wp::int32 var_worldid_in,
    wp::array_t<wp::float32> var_contact_dist_out,
    wp::array_t<wp::vec_t<3, wp::float32>> var_contact_pos_out,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_out,
    wp::array_t<wp::float32> var_contact_includemargin_out,
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_out,
    wp::array_t<wp::vec_t<2, wp::float32>> var_contact_solref_out,
    wp::array_t<wp::vec_t<2, wp::float32>> var_contact_solreffriction_out,
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_solimp_out,
    wp::array_t<wp::int32> var_contact_dim_out,
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_geom_out,
    wp::array_t<wp::int32> var_contact_efc_address_out,
    wp::array_t<wp::int32> var_contact_worldid_out,
    wp::array_t<wp::int32> var_contact_type_out,
    wp::array_t<wp::int32> var_contact_geomcollisionid_out,
    wp::array_t<wp::float32> var_contact_adhesion_out,
    wp::array_t<wp::int32> var_nacon_out)
{
    //---------
    // primal vars
    bool var_0;
    bool var_1;
    bool var_2;
    const wp::float32 var_3 = 0.0;
    bool var_4;
    wp::float32 var_5;
    bool var_6;
    wp::float32 var_7;
    bool var_8;
    bool var_9;
    const wp::float32 var_10 = 0.0;
    bool var_11;
    bool var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    bool var_15;
    bool var_16;
    const wp::int32 var_17 = 0;
    wp::int32 var_18;
    const wp::int32 var_19 = -2;
    bool var_20;
    bool var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    const wp::int32 var_24 = -1;
    bool var_25;
    const wp::int32 var_26 = 0;
    const wp::int32 var_27 = 0;
    bool var_28;
    const wp::int32 var_29 = 0;
    wp::int32 var_30;
    const wp::int32 var_31 = -1;
    bool var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 1;
    wp::int32 var_37;
    const wp::int32 var_38 = 0;
    bool var_39;
    const wp::int32 var_40 = 2;
    wp::int32 var_41;
    wp::int32 var_42;
    const wp::int32 var_43 = 0;
    const wp::int32 var_44 = 1;
    wp::int32 var_45;
    bool var_46;
    wp::float32 var_47;
    wp::shape_t* var_48;
    const wp::int32 var_49 = 1;
    wp::int32 var_50;
    wp::shape_t var_51;
    wp::range_t var_52;
    wp::int32 var_53;
    const wp::int32 var_54 = -1;
    wp::int32 var_55;
    const wp::int32 var_56 = 0;
    //---------
    // forward
    // def write_contact(                                                                     <L 214>
    // active = (dist_in < margin_in) or ((adhesion_in != 0.0) and (dist_in < margin_in + gap_in))       <L 255>
    var_1 = (var_dist_in < var_margin_in);
    var_0 = var_1;
    if (!var_0) {
        var_4 = (var_adhesion_in != var_3);
        var_2 = var_4;
        if (var_2) {
            var_5 = wp::add(var_margin_in, var_gap_in);
            var_6 = (var_dist_in < var_5);
            var_2 = var_2 && var_6;
        }
        var_0 = var_0 || var_2;
    }
    // detected = dist_in < margin_in + gap_in                                                <L 256>
    var_7 = wp::add(var_margin_in, var_gap_in);
    var_8 = (var_dist_in < var_7);
    // condim = wp.where((adhesion_in != 0.0) and (dist_in >= margin_in), 1, condim_in)       <L 257>
    var_11 = (var_adhesion_in != var_10);
    var_9 = var_11;
    if (var_9) {
        var_12 = (var_dist_in >= var_margin_in);
        var_9 = var_9 && var_12;
    }
    var_14 = wp::where(var_9, var_13, var_condim_in);
    // if (pairid_in[0] == -2 or not detected) and pairid_in[1] == -1:                        <L 260>
    var_18 = wp::extract(var_pairid_in, var_17);
    var_20 = (var_18 == var_19);
    var_16 = var_20;
    if (!var_16) {
        var_21 = wp::unot(var_8);
        var_16 = var_16 || var_21;
    }
    var_15 = var_16;
    if (var_15) {
        var_23 = wp::extract(var_pairid_in, var_22);
        var_25 = (var_23 == var_24);
        var_15 = var_15 && var_25;
    }
    if (var_15) {
        // return 0                                                                           <L 261>
        return var_26;
    }
    // contact_type = 0                                                                       <L 263>
    // if pairid_in[0] >= -1 and detected:                                                    <L 265>
    var_30 = wp::extract(var_pairid_in, var_29);
    var_32 = (var_30 >= var_31);
    var_28 = var_32;
    if (var_28) {
        var_28 = var_28 && var_8;
    }
    if (var_28) {
        // contact_type |= ContactType.CONSTRAINT                                             <L 266>
        var_34 = wp::bit_or(var_27, var_33);
    }
    var_35 = wp::where(var_28, var_34, var_27);
    // if pairid_in[1] >= 0:                                                                  <L 268>
    var_37 = wp::extract(var_pairid_in, var_36);
    var_39 = (var_37 >= var_38);
    if (var_39) {
        // contact_type |= ContactType.SENSOR                                                 <L 269>
        var_41 = wp::bit_or(var_35, var_40);
    }
    var_42 = wp::where(var_39, var_41, var_35);
    // cid = wp.atomic_add(nacon_out, 0, 1)  # kernel_analyzer: ignore[atomic]                <L 271>
    var_45 = wp::atomic_add(var_nacon_out, var_43, var_44);
    // if cid < naconmax_in:                                                                  <L 272>
    var_46 = (var_45 < var_naconmax_in);
    if (var_46) {
        // contact_dist_out[cid] = dist_in                                                    <L 273>
        wp::array_store(var_contact_dist_out, var_45, var_dist_in);
        // contact_pos_out[cid] = pos_in                                                      <L 274>
        wp::array_store(var_contact_pos_out, var_45, var_pos_in);
        // contact_frame_out[cid] = frame_in                                                  <L 275>
        wp::array_store(var_contact_frame_out, var_45, var_frame_in);
        // contact_geom_out[cid] = geoms_in                                                   <L 276>
        wp::array_store(var_contact_geom_out, var_45, var_geoms_in);
        // contact_worldid_out[cid] = worldid_in                                              <L 277>
        wp::array_store(var_contact_worldid_out, var_45, var_worldid_in);
        // includemargin = margin_in                                                          <L 278>
        var_47 = wp::copy(var_margin_in);
        // contact_includemargin_out[cid] = includemargin                                     <L 279>
        wp::array_store(var_contact_includemargin_out, var_45, var_47);
        // contact_dim_out[cid] = condim                                                      <L 280>
        wp::array_store(var_contact_dim_out, var_45, var_14);
        // contact_friction_out[cid] = friction_in                                            <L 281>
        wp::array_store(var_contact_friction_out, var_45, var_friction_in);
        // contact_solref_out[cid] = solref_in                                                <L 282>
        wp::array_store(var_contact_solref_out, var_45, var_solref_in);
        // contact_solreffriction_out[cid] = solreffriction_in                                <L 283>
        wp::array_store(var_contact_solreffriction_out, var_45, var_solreffriction_in);
        // contact_solimp_out[cid] = solimp_in                                                <L 284>
        wp::array_store(var_contact_solimp_out, var_45, var_solimp_in);
        // contact_adhesion_out[cid] = adhesion_in                                            <L 285>
        wp::array_store(var_contact_adhesion_out, var_45, var_adhesion_in);
        // contact_type_out[cid] = contact_type                                               <L 286>
        wp::array_store(var_contact_type_out, var_45, var_42);
        // contact_geomcollisionid_out[cid] = id_                                             <L 287>
        wp::array_store(var_contact_geomcollisionid_out, var_45, var_id_);
        // for i in range(contact_efc_address_out.shape[1]):                                  <L 288>
        var_48 = &(var_contact_efc_address_out.shape);
        var_51 = wp::load(var_48);
        var_50 = wp::extract(var_51, var_49);
        var_52 = wp::range(var_50);
        start_for_1:;
            if (iter_cmp(var_52) == 0) goto end_for_1;
            var_53 = wp::iter_next(var_52);
            // contact_efc_address_out[cid, i] = -1                                           <L 289>
            wp::array_store(var_contact_efc_address_out, var_45, var_53, var_54);
            goto start_for_1;
        end_for_1:;
        // return int(active)                                                                 <L 290>
        var_55 = wp::int(var_0);
        return var_55;
    }
    // return 0                                                                               <L 291>
    return var_56;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:120
static void adj_support_0(
    Geom_4022bfa7 var_geom,
    wp::int32 var_geomtype,
    wp::vec_t<3, wp::float32> var_dir,
    Geom_4022bfa7 & adj_geom,
    wp::int32 & adj_geomtype,
    wp::vec_t<3, wp::float32> & adj_dir,
    SupportPoint_e82efc60 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_convex.py:62
static void adj__hfield_filter_0(
    wp::array_t<wp::int32> var_geom_type,
    wp::array_t<wp::int32> var_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size,
    wp::array_t<wp::float32> var_geom_rbound,
    wp::array_t<wp::float32> var_geom_margin,
    wp::array_t<wp::int32> var_mesh_vertadr,
    wp::array_t<wp::int32> var_mesh_vertnum,
    wp::array_t<wp::int32> var_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert,
    wp::array_t<wp::int32> var_mesh_graph,
    wp::array_t<wp::vec_t<4, wp::float32>> var_hfield_size,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in,
    wp::int32 var_worldid,
    wp::int32 var_g1,
    wp::int32 var_g2,
    bool & ret_0,
    wp::float32 & ret_1,
    wp::float32 & ret_2,
    wp::float32 & ret_3,
    wp::float32 & ret_4,
    wp::float32 & ret_5,
    wp::float32 & ret_6,
    wp::array_t<wp::int32> & adj_geom_type,
    wp::array_t<wp::int32> & adj_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_size,
    wp::array_t<wp::float32> & adj_geom_rbound,
    wp::array_t<wp::float32> & adj_geom_margin,
    wp::array_t<wp::int32> & adj_mesh_vertadr,
    wp::array_t<wp::int32> & adj_mesh_vertnum,
    wp::array_t<wp::int32> & adj_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_mesh_vert,
    wp::array_t<wp::int32> & adj_mesh_graph,
    wp::array_t<wp::vec_t<4, wp::float32>> & adj_hfield_size,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> & adj_geom_xmat_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_g1,
    wp::int32 & adj_g2,
    bool & adj_ret_0,
    wp::float32 & adj_ret_1,
    wp::float32 & adj_ret_2,
    wp::float32 & adj_ret_3,
    wp::float32 & adj_ret_4,
    wp::float32 & adj_ret_5,
    wp::float32 & adj_ret_6)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:294
static void adj_contact_margin_gap_0(
    wp::array_t<wp::float32> var_geom_margin,
    wp::array_t<wp::float32> var_geom_gap,
    wp::array_t<wp::float32> var_pair_margin,
    wp::array_t<wp::float32> var_pair_gap,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_pairid,
    wp::int32 var_worldid,
    wp::float32 & ret_0,
    wp::float32 & ret_1,
    wp::array_t<wp::float32> & adj_geom_margin,
    wp::array_t<wp::float32> & adj_geom_gap,
    wp::array_t<wp::float32> & adj_pair_margin,
    wp::array_t<wp::float32> & adj_pair_gap,
    wp::vec_t<2, wp::int32> & adj_geoms,
    wp::int32 & adj_pairid,
    wp::int32 & adj_worldid,
    wp::float32 & adj_ret_0,
    wp::float32 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static void adj_safe_div_0(
    wp::float32 var_x,
    wp::float32 var_y,
    wp::float32 & adj_x,
    wp::float32 & adj_y,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:320
static void adj_contact_material_params_0(
    wp::array_t<wp::int32> var_geom_condim,
    wp::array_t<wp::int32> var_geom_priority,
    wp::array_t<wp::float32> var_geom_solmix,
    wp::array_t<wp::vec_t<2, wp::float32>> var_geom_solref,
    wp::array_t<wp::vec_t<5, wp::float32>> var_geom_solimp,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_friction,
    wp::array_t<wp::float32> var_geom_adhesion,
    wp::array_t<wp::int32> var_pair_dim,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solref,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solreffriction,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_solimp,
    wp::array_t<wp::float32> var_pair_adhesion,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_friction,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_pairid,
    wp::int32 var_worldid,
    wp::int32 & ret_0,
    wp::vec_t<5, wp::float32> & ret_1,
    wp::vec_t<2, wp::float32> & ret_2,
    wp::vec_t<2, wp::float32> & ret_3,
    wp::vec_t<5, wp::float32> & ret_4,
    wp::float32 & ret_5,
    wp::array_t<wp::int32> & adj_geom_condim,
    wp::array_t<wp::int32> & adj_geom_priority,
    wp::array_t<wp::float32> & adj_geom_solmix,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_geom_solref,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_geom_solimp,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_friction,
    wp::array_t<wp::float32> & adj_geom_adhesion,
    wp::array_t<wp::int32> & adj_pair_dim,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_pair_solref,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_pair_solreffriction,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_pair_solimp,
    wp::array_t<wp::float32> & adj_pair_adhesion,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_pair_friction,
    wp::vec_t<2, wp::int32> & adj_geoms,
    wp::int32 & adj_pairid,
    wp::int32 & adj_worldid,
    wp::int32 & adj_ret_0,
    wp::vec_t<5, wp::float32> & adj_ret_1,
    wp::vec_t<2, wp::float32> & adj_ret_2,
    wp::vec_t<2, wp::float32> & adj_ret_3,
    wp::vec_t<5, wp::float32> & adj_ret_4,
    wp::float32 & adj_ret_5)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:416
static void adj_contact_params_0(
    wp::array_t<wp::int32> var_geom_condim,
    wp::array_t<wp::int32> var_geom_priority,
    wp::array_t<wp::float32> var_geom_solmix,
    wp::array_t<wp::vec_t<2, wp::float32>> var_geom_solref,
    wp::array_t<wp::vec_t<5, wp::float32>> var_geom_solimp,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_friction,
    wp::array_t<wp::float32> var_geom_margin,
    wp::array_t<wp::float32> var_geom_gap,
    wp::array_t<wp::float32> var_geom_adhesion,
    wp::array_t<wp::int32> var_pair_dim,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solref,
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solreffriction,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_solimp,
    wp::array_t<wp::float32> var_pair_margin,
    wp::array_t<wp::float32> var_pair_gap,
    wp::array_t<wp::float32> var_pair_adhesion,
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_friction,
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pair_in,
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pairid_in,
    wp::int32 var_cid,
    wp::int32 var_worldid,
    wp::vec_t<2, wp::int32> & ret_0,
    wp::float32 & ret_1,
    wp::float32 & ret_2,
    wp::int32 & ret_3,
    wp::vec_t<5, wp::float32> & ret_4,
    wp::vec_t<2, wp::float32> & ret_5,
    wp::vec_t<2, wp::float32> & ret_6,
    wp::vec_t<5, wp::float32> & ret_7,
    wp::float32 & ret_8,
    wp::array_t<wp::int32> & adj_geom_condim,
    wp::array_t<wp::int32> & adj_geom_priority,
    wp::array_t<wp::float32> & adj_geom_solmix,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_geom_solref,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_geom_solimp,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_friction,
    wp::array_t<wp::float32> & adj_geom_margin,
    wp::array_t<wp::float32> & adj_geom_gap,
    wp::array_t<wp::float32> & adj_geom_adhesion,
    wp::array_t<wp::int32> & adj_pair_dim,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_pair_solref,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_pair_solreffriction,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_pair_solimp,
    wp::array_t<wp::float32> & adj_pair_margin,
    wp::array_t<wp::float32> & adj_pair_gap,
    wp::array_t<wp::float32> & adj_pair_adhesion,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_pair_friction,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_collision_pair_in,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_collision_pairid_in,
    wp::int32 & adj_cid,
    wp::int32 & adj_worldid,
    wp::vec_t<2, wp::int32> & adj_ret_0,
    wp::float32 & adj_ret_1,
    wp::float32 & adj_ret_2,
    wp::int32 & adj_ret_3,
    wp::vec_t<5, wp::float32> & adj_ret_4,
    wp::vec_t<2, wp::float32> & adj_ret_5,
    wp::vec_t<2, wp::float32> & adj_ret_6,
    wp::vec_t<5, wp::float32> & adj_ret_7,
    wp::float32 & adj_ret_8)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:65
static void adj_geom_collision_pair_from_types_0(
    wp::array_t<wp::int32> var_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size,
    wp::array_t<wp::int32> var_mesh_vertadr,
    wp::array_t<wp::int32> var_mesh_vertnum,
    wp::array_t<wp::int32> var_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert,
    wp::array_t<wp::int32> var_mesh_graph,
    wp::array_t<wp::int32> var_mesh_polynum,
    wp::array_t<wp::int32> var_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_polynormal,
    wp::array_t<wp::int32> var_mesh_polyvertadr,
    wp::array_t<wp::int32> var_mesh_polyvertnum,
    wp::array_t<wp::int32> var_mesh_polyvert,
    wp::array_t<wp::int32> var_mesh_polymapadr,
    wp::array_t<wp::int32> var_mesh_polymapnum,
    wp::array_t<wp::int32> var_mesh_polymap,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in,
    wp::int32 var_geom_type1,
    wp::int32 var_geom_type2,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_worldid,
    Geom_4022bfa7 & ret_0,
    Geom_4022bfa7 & ret_1,
    wp::array_t<wp::int32> & adj_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_size,
    wp::array_t<wp::int32> & adj_mesh_vertadr,
    wp::array_t<wp::int32> & adj_mesh_vertnum,
    wp::array_t<wp::int32> & adj_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_mesh_vert,
    wp::array_t<wp::int32> & adj_mesh_graph,
    wp::array_t<wp::int32> & adj_mesh_polynum,
    wp::array_t<wp::int32> & adj_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_mesh_polynormal,
    wp::array_t<wp::int32> & adj_mesh_polyvertadr,
    wp::array_t<wp::int32> & adj_mesh_polyvertnum,
    wp::array_t<wp::int32> & adj_mesh_polyvert,
    wp::array_t<wp::int32> & adj_mesh_polymapadr,
    wp::array_t<wp::int32> & adj_mesh_polymapnum,
    wp::array_t<wp::int32> & adj_mesh_polymap,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> & adj_geom_xmat_in,
    wp::int32 & adj_geom_type1,
    wp::int32 & adj_geom_type2,
    wp::vec_t<2, wp::int32> & adj_geoms,
    wp::int32 & adj_worldid,
    Geom_4022bfa7 & adj_ret_0,
    Geom_4022bfa7 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:158
static void adj_geom_collision_pair_0(
    wp::array_t<wp::int32> var_geom_type,
    wp::array_t<wp::int32> var_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size,
    wp::array_t<wp::int32> var_mesh_vertadr,
    wp::array_t<wp::int32> var_mesh_vertnum,
    wp::array_t<wp::int32> var_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert,
    wp::array_t<wp::int32> var_mesh_graph,
    wp::array_t<wp::int32> var_mesh_polynum,
    wp::array_t<wp::int32> var_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_polynormal,
    wp::array_t<wp::int32> var_mesh_polyvertadr,
    wp::array_t<wp::int32> var_mesh_polyvertnum,
    wp::array_t<wp::int32> var_mesh_polyvert,
    wp::array_t<wp::int32> var_mesh_polymapadr,
    wp::array_t<wp::int32> var_mesh_polymapnum,
    wp::array_t<wp::int32> var_mesh_polymap,
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in,
    wp::vec_t<2, wp::int32> var_geoms,
    wp::int32 var_worldid,
    Geom_4022bfa7 & ret_0,
    Geom_4022bfa7 & ret_1,
    wp::array_t<wp::int32> & adj_geom_type,
    wp::array_t<wp::int32> & adj_geom_dataid,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_size,
    wp::array_t<wp::int32> & adj_mesh_vertadr,
    wp::array_t<wp::int32> & adj_mesh_vertnum,
    wp::array_t<wp::int32> & adj_mesh_graphadr,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_mesh_vert,
    wp::array_t<wp::int32> & adj_mesh_graph,
    wp::array_t<wp::int32> & adj_mesh_polynum,
    wp::array_t<wp::int32> & adj_mesh_polyadr,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_mesh_polynormal,
    wp::array_t<wp::int32> & adj_mesh_polyvertadr,
    wp::array_t<wp::int32> & adj_mesh_polyvertnum,
    wp::array_t<wp::int32> & adj_mesh_polyvert,
    wp::array_t<wp::int32> & adj_mesh_polymapadr,
    wp::array_t<wp::int32> & adj_mesh_polymapnum,
    wp::array_t<wp::int32> & adj_mesh_polymap,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_geom_xpos_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> & adj_geom_xmat_in,
    wp::vec_t<2, wp::int32> & adj_geoms,
    wp::int32 & adj_worldid,
    Geom_4022bfa7 & adj_ret_0,
    Geom_4022bfa7 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2596
static void adj__supports_multiccd_0(
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:113
static void adj__discrete_geoms_0(
    wp::int32 var_g1,
    wp::int32 var_g2,
    wp::int32 & adj_g1,
    wp::int32 & adj_g2,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:618
static void adj__gjk_support_0(
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::vec_t<3, wp::float32> var_x_k,
    wp::float32 var_x_norm,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::int32 var_n,
    bool var_is_discrete,
    SupportPoint_e82efc60 & ret_0,
    SupportPoint_e82efc60 & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::vec_t<3, wp::float32> & adj_x_k,
    wp::float32 & adj_x_norm,
    wp::mat_t<4, 3, wp::float32> & adj_simplex,
    wp::int32 & adj_n,
    bool & adj_is_discrete,
    SupportPoint_e82efc60 & adj_ret_0,
    SupportPoint_e82efc60 & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:316
static void adj__det3_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> & adj_v1,
    wp::vec_t<3, wp::float32> & adj_v2,
    wp::vec_t<3, wp::float32> & adj_v3,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:321
static void adj__same_sign_0(
    wp::float32 var_a,
    wp::float32 var_b,
    wp::float32 & adj_a,
    wp::float32 & adj_b,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:337
static void adj__project_origin_plane_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::int32 & ret_1,
    wp::vec_t<3, wp::float32> & adj_v1,
    wp::vec_t<3, wp::float32> & adj_v2,
    wp::vec_t<3, wp::float32> & adj_v3,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::int32 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:330
static void adj__project_origin_line_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> & adj_v1,
    wp::vec_t<3, wp::float32> & adj_v2,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:590
static void adj__S1D_0(
    wp::vec_t<3, wp::float32> var_s1,
    wp::vec_t<3, wp::float32> var_s2,
    wp::vec_t<3, wp::float32> & adj_s1,
    wp::vec_t<3, wp::float32> & adj_s2,
    wp::vec_t<2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:445
static void adj__S2D_0(
    wp::vec_t<3, wp::float32> var_s1,
    wp::vec_t<3, wp::float32> var_s2,
    wp::vec_t<3, wp::float32> var_s3,
    wp::vec_t<3, wp::float32> & adj_s1,
    wp::vec_t<3, wp::float32> & adj_s2,
    wp::vec_t<3, wp::float32> & adj_s3,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:369
static void adj__S3D_0(
    wp::vec_t<3, wp::float32> var_s1,
    wp::vec_t<3, wp::float32> var_s2,
    wp::vec_t<3, wp::float32> var_s3,
    wp::vec_t<3, wp::float32> var_s4,
    wp::vec_t<3, wp::float32> & adj_s1,
    wp::vec_t<3, wp::float32> & adj_s2,
    wp::vec_t<3, wp::float32> & adj_s3,
    wp::vec_t<3, wp::float32> & adj_s4,
    wp::vec_t<4, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:303
static void adj__subdistance_0(
    wp::int32 var_n,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::int32 & adj_n,
    wp::mat_t<4, 3, wp::float32> & adj_simplex,
    wp::vec_t<4, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:292
static void adj__linear_combine_0(
    wp::int32 var_n,
    wp::vec_t<4, wp::float32> var_scl,
    wp::mat_t<4, 3, wp::float32> var_mat,
    wp::int32 & adj_n,
    wp::vec_t<4, wp::float32> & adj_scl,
    wp::mat_t<4, 3, wp::float32> & adj_mat,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:661
static void adj_gjk_0(
    wp::float32 var_tolerance,
    wp::int32 var_gjk_iterations,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::vec_t<3, wp::float32> var_x1_0,
    wp::vec_t<3, wp::float32> var_x2_0,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::float32 var_cutoff,
    bool var_is_discrete,
    wp::float32 & adj_tolerance,
    wp::int32 & adj_gjk_iterations,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::vec_t<3, wp::float32> & adj_x1_0,
    wp::vec_t<3, wp::float32> & adj_x2_0,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::float32 & adj_cutoff,
    bool & adj_is_discrete,
    GJKResult_8184e255 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:814
static void adj__tri_affine_coord_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> var_p,
    wp::vec_t<3, wp::float32> & adj_v1,
    wp::vec_t<3, wp::float32> & adj_v2,
    wp::vec_t<3, wp::float32> & adj_v3,
    wp::vec_t<3, wp::float32> & adj_p,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/warp/_src/math.py:0
static void adj_norm_l2_0(
    wp::vec_t<3, wp::float32> var_v,
    wp::vec_t<3, wp::float32> & adj_v,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2549
static void adj__inflate_0(
    GJKResult_8184e255 var_result,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::float32 var_margin1,
    wp::float32 var_margin2,
    wp::float32 & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    GJKResult_8184e255 & adj_result,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::float32 & adj_margin1,
    wp::float32 & adj_margin2,
    wp::float32 & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2632
static void adj_gjk_phase_0(
    wp::float32 var_tolerance,
    wp::float32 var_cutoff,
    wp::int32 var_gjk_iterations,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::vec_t<3, wp::float32> var_x_1,
    wp::vec_t<3, wp::float32> var_x_2,
    bool & ret_0,
    wp::float32 & ret_1,
    wp::int32 & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::vec_t<3, wp::float32> & ret_4,
    GJKResult_8184e255 & ret_5,
    Geom_4022bfa7 & ret_6,
    Geom_4022bfa7 & ret_7,
    wp::float32 & adj_tolerance,
    wp::float32 & adj_cutoff,
    wp::int32 & adj_gjk_iterations,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::vec_t<3, wp::float32> & adj_x_1,
    wp::vec_t<3, wp::float32> & adj_x_2,
    bool & adj_ret_0,
    wp::float32 & adj_ret_1,
    wp::int32 & adj_ret_2,
    wp::vec_t<3, wp::float32> & adj_ret_3,
    wp::vec_t<3, wp::float32> & adj_ret_4,
    GJKResult_8184e255 & adj_ret_5,
    Geom_4022bfa7 & adj_ret_6,
    Geom_4022bfa7 & adj_ret_7)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2605
static void adj__gjk_simplex_to_epa_0(
    GJKResult_8184e255 var_result,
    wp::array_t<wp::vec_t<3, wp::float32>> var_vert_out,
    wp::array_t<wp::int32> var_vert_index_out,
    wp::array_t<wp::int32> var_face_out,
    GJKResult_8184e255 & adj_result,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_vert_out,
    wp::array_t<wp::int32> & adj_vert_index_out,
    wp::array_t<wp::int32> & adj_face_out,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:913
static void adj__rotmat_0(
    wp::vec_t<3, wp::float32> var_axis,
    wp::vec_t<3, wp::float32> & adj_axis,
    wp::mat_t<3, 3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:275
static void adj__epa_support_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_idx,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geom1_type,
    wp::int32 var_geom2_type,
    wp::vec_t<3, wp::float32> var_dir,
    wp::int32 & ret_0,
    wp::int32 & ret_1,
    Polytope_10582b13 & adj_pt,
    wp::int32 & adj_idx,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geom1_type,
    wp::int32 & adj_geom2_type,
    wp::vec_t<3, wp::float32> & adj_dir,
    wp::int32 & adj_ret_0,
    wp::int32 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:249
static void adj__attach_face_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_idx,
    wp::int32 var_v1,
    wp::int32 var_v2,
    wp::int32 var_v3,
    Polytope_10582b13 & adj_pt,
    wp::int32 & adj_idx,
    wp::int32 & adj_v1,
    wp::int32 & adj_v2,
    wp::int32 & adj_v3,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:874
static void adj__replace_simplex3_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_v1,
    wp::int32 var_v2,
    wp::int32 var_v3,
    Polytope_10582b13 & adj_pt,
    wp::int32 & adj_v1,
    wp::int32 & adj_v2,
    wp::int32 & adj_v3,
    GJKResult_8184e255 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:935
static void adj__ray_triangle_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> var_v4,
    wp::vec_t<3, wp::float32> var_v5,
    wp::vec_t<3, wp::float32> & adj_v1,
    wp::vec_t<3, wp::float32> & adj_v2,
    wp::vec_t<3, wp::float32> & adj_v3,
    wp::vec_t<3, wp::float32> & adj_v4,
    wp::vec_t<3, wp::float32> & adj_v5,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1049
static void adj__polytope2_0(
    Polytope_10582b13 var_pt,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::mat_t<4, 3, wp::float32> var_simplex1,
    wp::mat_t<4, 3, wp::float32> var_simplex2,
    wp::vec_t<4, wp::int32> var_simplex_index1,
    wp::vec_t<4, wp::int32> var_simplex_index2,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    Polytope_10582b13 & ret_0,
    GJKResult_8184e255 & ret_1,
    Polytope_10582b13 & adj_pt,
    wp::mat_t<4, 3, wp::float32> & adj_simplex,
    wp::mat_t<4, 3, wp::float32> & adj_simplex1,
    wp::mat_t<4, 3, wp::float32> & adj_simplex2,
    wp::vec_t<4, wp::int32> & adj_simplex_index1,
    wp::vec_t<4, wp::int32> & adj_simplex_index2,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    Polytope_10582b13 & adj_ret_0,
    GJKResult_8184e255 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:801
static void adj__same_side_0(
    wp::vec_t<3, wp::float32> var_p0,
    wp::vec_t<3, wp::float32> var_p1,
    wp::vec_t<3, wp::float32> var_p2,
    wp::vec_t<3, wp::float32> var_p3,
    wp::vec_t<3, wp::float32> & adj_p0,
    wp::vec_t<3, wp::float32> & adj_p1,
    wp::vec_t<3, wp::float32> & adj_p2,
    wp::vec_t<3, wp::float32> & adj_p3,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:809
static void adj__test_tetra_0(
    wp::vec_t<3, wp::float32> var_p0,
    wp::vec_t<3, wp::float32> var_p1,
    wp::vec_t<3, wp::float32> var_p2,
    wp::vec_t<3, wp::float32> var_p3,
    wp::vec_t<3, wp::float32> & adj_p0,
    wp::vec_t<3, wp::float32> & adj_p1,
    wp::vec_t<3, wp::float32> & adj_p2,
    wp::vec_t<3, wp::float32> & adj_p3,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1235
static void adj__polytope4_0(
    Polytope_10582b13 var_pt,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::mat_t<4, 3, wp::float32> var_simplex1,
    wp::mat_t<4, 3, wp::float32> var_simplex2,
    wp::vec_t<4, wp::int32> var_simplex_index1,
    wp::vec_t<4, wp::int32> var_simplex_index2,
    Polytope_10582b13 & ret_0,
    GJKResult_8184e255 & ret_1,
    Polytope_10582b13 & adj_pt,
    wp::mat_t<4, 3, wp::float32> & adj_simplex,
    wp::mat_t<4, 3, wp::float32> & adj_simplex1,
    wp::mat_t<4, 3, wp::float32> & adj_simplex2,
    wp::vec_t<4, wp::int32> & adj_simplex_index1,
    wp::vec_t<4, wp::int32> & adj_simplex_index2,
    Polytope_10582b13 & adj_ret_0,
    GJKResult_8184e255 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:857
static void adj__tri_point_intersect_0(
    wp::vec_t<3, wp::float32> var_v1,
    wp::vec_t<3, wp::float32> var_v2,
    wp::vec_t<3, wp::float32> var_v3,
    wp::vec_t<3, wp::float32> var_p,
    wp::vec_t<3, wp::float32> & adj_v1,
    wp::vec_t<3, wp::float32> & adj_v2,
    wp::vec_t<3, wp::float32> & adj_v3,
    wp::vec_t<3, wp::float32> & adj_p,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1142
static void adj__polytope3_0(
    Polytope_10582b13 var_pt,
    wp::float32 var_dist,
    wp::mat_t<4, 3, wp::float32> var_simplex,
    wp::mat_t<4, 3, wp::float32> var_simplex1,
    wp::mat_t<4, 3, wp::float32> var_simplex2,
    wp::vec_t<4, wp::int32> var_simplex_index1,
    wp::vec_t<4, wp::int32> var_simplex_index2,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    Polytope_10582b13 & adj_pt,
    wp::float32 & adj_dist,
    wp::mat_t<4, 3, wp::float32> & adj_simplex,
    wp::mat_t<4, 3, wp::float32> & adj_simplex1,
    wp::mat_t<4, 3, wp::float32> & adj_simplex2,
    wp::vec_t<4, wp::int32> & adj_simplex_index1,
    wp::vec_t<4, wp::int32> & adj_simplex_index2,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    Polytope_10582b13 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1341
static void adj__is_invalid_face_0(
    wp::int32 var_face,
    wp::int32 & adj_face,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1323
static void adj__delete_face_0(
    wp::int32 var_face,
    wp::int32 & adj_face,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1317
static void adj__get_face_verts_0(
    wp::int32 var_face,
    wp::int32 & adj_face,
    wp::vec_t<3, wp::int32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:953
static void adj__add_edge_0(
    Polytope_10582b13 var_pt,
    wp::int32 var_e1,
    wp::int32 var_e2,
    Polytope_10582b13 & adj_pt,
    wp::int32 & adj_e1,
    wp::int32 & adj_e2,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1329
static void adj__is_face_deleted_0(
    wp::int32 var_face,
    wp::int32 & adj_face,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:948
static void adj__get_edge_0(
    wp::int32 var_edge,
    wp::int32 & adj_edge,
    wp::vec_t<2, wp::int32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1335
static void adj__invalidate_face_0(
    wp::int32 var_face,
    wp::int32 & adj_face,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:975
static void adj__epa_witness_0(
    Polytope_10582b13 var_pt,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::int32 var_face_idx,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::float32 & ret_2,
    Polytope_10582b13 & adj_pt,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::int32 & adj_face_idx,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::float32 & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:1347
static void adj__epa_0(
    wp::float32 var_tolerance,
    wp::int32 var_epa_iterations,
    Polytope_10582b13 var_pt,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    bool var_is_discrete,
    bool var_warn_overflow,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> var_overflow_out,
    wp::float32 & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::int32 & ret_3,
    wp::float32 & adj_tolerance,
    wp::int32 & adj_epa_iterations,
    Polytope_10582b13 & adj_pt,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    bool & adj_is_discrete,
    bool & adj_warn_overflow,
    wp::int32 & adj_worldid,
    wp::array_t<wp::int32> & adj_overflow_out,
    wp::float32 & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2,
    wp::int32 & adj_ret_3)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2713
static void adj_epa_phase_0(
    wp::float32 var_tolerance,
    wp::int32 var_epa_iterations,
    GJKResult_8184e255 var_result,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::array_t<wp::vec_t<3, wp::float32>> var_vert,
    wp::array_t<wp::int32> var_vert_index,
    wp::array_t<wp::int32> var_face,
    wp::array_t<wp::vec_t<3, wp::float32>> var_face_pr,
    wp::array_t<wp::float32> var_face_norm2,
    wp::array_t<wp::int32> var_horizon,
    bool var_warn_overflow,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> var_overflow_out,
    wp::float32 & ret_0,
    wp::int32 & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::int32 & ret_4,
    wp::float32 & adj_tolerance,
    wp::int32 & adj_epa_iterations,
    GJKResult_8184e255 & adj_result,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_vert,
    wp::array_t<wp::int32> & adj_vert_index,
    wp::array_t<wp::int32> & adj_face,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_face_pr,
    wp::array_t<wp::float32> & adj_face_norm2,
    wp::array_t<wp::int32> & adj_horizon,
    bool & adj_warn_overflow,
    wp::int32 & adj_worldid,
    wp::array_t<wp::int32> & adj_overflow_out,
    wp::float32 & adj_ret_0,
    wp::int32 & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2,
    wp::vec_t<3, wp::float32> & adj_ret_3,
    wp::int32 & adj_ret_4)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_gjk.py:2816
static void adj_ccd_0(
    wp::float32 var_tolerance,
    wp::float32 var_cutoff,
    wp::int32 var_gjk_iterations,
    wp::int32 var_epa_iterations,
    Geom_4022bfa7 var_geom1,
    Geom_4022bfa7 var_geom2,
    wp::int32 var_geomtype1,
    wp::int32 var_geomtype2,
    wp::vec_t<3, wp::float32> var_x_1,
    wp::vec_t<3, wp::float32> var_x_2,
    wp::array_t<wp::vec_t<3, wp::float32>> var_vert,
    wp::array_t<wp::int32> var_vert_index,
    wp::array_t<wp::int32> var_face,
    wp::array_t<wp::vec_t<3, wp::float32>> var_face_pr,
    wp::array_t<wp::float32> var_face_norm2,
    wp::array_t<wp::int32> var_horizon,
    bool var_warn_overflow,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> var_overflow_out,
    wp::float32 & ret_0,
    wp::int32 & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::int32 & ret_4,
    wp::float32 & adj_tolerance,
    wp::float32 & adj_cutoff,
    wp::int32 & adj_gjk_iterations,
    wp::int32 & adj_epa_iterations,
    Geom_4022bfa7 & adj_geom1,
    Geom_4022bfa7 & adj_geom2,
    wp::int32 & adj_geomtype1,
    wp::int32 & adj_geomtype2,
    wp::vec_t<3, wp::float32> & adj_x_1,
    wp::vec_t<3, wp::float32> & adj_x_2,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_vert,
    wp::array_t<wp::int32> & adj_vert_index,
    wp::array_t<wp::int32> & adj_face,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_face_pr,
    wp::array_t<wp::float32> & adj_face_norm2,
    wp::array_t<wp::int32> & adj_horizon,
    bool & adj_warn_overflow,
    wp::int32 & adj_worldid,
    wp::array_t<wp::int32> & adj_overflow_out,
    wp::float32 & adj_ret_0,
    wp::int32 & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2,
    wp::vec_t<3, wp::float32> & adj_ret_3,
    wp::int32 & adj_ret_4)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:247
static void adj_orthogonals_0(
    wp::vec_t<3, wp::float32> var_a,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & adj_a,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:291
static void adj_make_frame_0(
    wp::vec_t<3, wp::float32> var_a,
    wp::vec_t<3, wp::float32> & adj_a,
    wp::mat_t<3, 3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_core.py:213
static void adj_write_contact_0(
    wp::int32 var_naconmax_in,
    wp::int32 var_id_,
    wp::float32 var_dist_in,
    wp::vec_t<3, wp::float32> var_pos_in,
    wp::mat_t<3, 3, wp::float32> var_frame_in,
    wp::float32 var_margin_in,
    wp::float32 var_gap_in,
    wp::int32 var_condim_in,
    wp::vec_t<5, wp::float32> var_friction_in,
    wp::vec_t<2, wp::float32> var_solref_in,
    wp::vec_t<2, wp::float32> var_solreffriction_in,
    wp::vec_t<5, wp::float32> var_solimp_in,
    wp::float32 var_adhesion_in,
    wp::vec_t<2, wp::int32> var_geoms_in,
    wp::vec_t<2, wp::int32> var_pairid_in,
    wp::int32 var_worldid_in,
    wp::array_t<wp::float32> var_contact_dist_out,
    wp::array_t<wp::vec_t<3, wp::float32>> var_contact_pos_out,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_out,
    wp::array_t<wp::float32> var_contact_includemargin_out,
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_out,
    wp::array_t<wp::vec_t<2, wp::float32>> var_contact_solref_out,
    wp::array_t<wp::vec_t<2, wp::float32>> var_contact_solreffriction_out,
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_solimp_out,
    wp::array_t<wp::int32> var_contact_dim_out,
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_geom_out,
    wp::array_t<wp::int32> var_contact_efc_address_out,
    wp::array_t<wp::int32> var_contact_worldid_out,
    wp::array_t<wp::int32> var_contact_type_out,
    wp::array_t<wp::int32> var_contact_geomcollisionid_out,
    wp::array_t<wp::float32> var_contact_adhesion_out,
    wp::array_t<wp::int32> var_nacon_out,
    wp::int32 & adj_naconmax_in,
    wp::int32 & adj_id_,
    wp::float32 & adj_dist_in,
    wp::vec_t<3, wp::float32> & adj_pos_in,
    wp::mat_t<3, 3, wp::float32> & adj_frame_in,
    wp::float32 & adj_margin_in,
    wp::float32 & adj_gap_in,
    wp::int32 & adj_condim_in,
    wp::vec_t<5, wp::float32> & adj_friction_in,
    wp::vec_t<2, wp::float32> & adj_solref_in,
    wp::vec_t<2, wp::float32> & adj_solreffriction_in,
    wp::vec_t<5, wp::float32> & adj_solimp_in,
    wp::float32 & adj_adhesion_in,
    wp::vec_t<2, wp::int32> & adj_geoms_in,
    wp::vec_t<2, wp::int32> & adj_pairid_in,
    wp::int32 & adj_worldid_in,
    wp::array_t<wp::float32> & adj_contact_dist_out,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_contact_pos_out,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> & adj_contact_frame_out,
    wp::array_t<wp::float32> & adj_contact_includemargin_out,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_contact_friction_out,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_contact_solref_out,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_contact_solreffriction_out,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_contact_solimp_out,
    wp::array_t<wp::int32> & adj_contact_dim_out,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_contact_geom_out,
    wp::array_t<wp::int32> & adj_contact_efc_address_out,
    wp::array_t<wp::int32> & adj_contact_worldid_out,
    wp::array_t<wp::int32> & adj_contact_type_out,
    wp::array_t<wp::int32> & adj_contact_geomcollisionid_out,
    wp::array_t<wp::float32> & adj_contact_adhesion_out,
    wp::array_t<wp::int32> & adj_nacon_out,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args_ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379 {
    wp::array_t<wp::float32> opt_ccd_tolerance;
    wp::array_t<wp::int32> geom_type;
    wp::array_t<wp::int32> geom_condim;
    wp::array_t<wp::int32> geom_dataid;
    wp::array_t<wp::int32> geom_priority;
    wp::array_t<wp::float32> geom_solmix;
    wp::array_t<wp::vec_t<2, wp::float32>> geom_solref;
    wp::array_t<wp::vec_t<5, wp::float32>> geom_solimp;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_size;
    wp::array_t<wp::float32> geom_rbound;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_friction;
    wp::array_t<wp::float32> geom_margin;
    wp::array_t<wp::float32> geom_gap;
    wp::array_t<wp::float32> geom_adhesion;
    wp::array_t<wp::int32> mesh_vertadr;
    wp::array_t<wp::int32> mesh_vertnum;
    wp::array_t<wp::int32> mesh_graphadr;
    wp::array_t<wp::vec_t<3, wp::float32>> mesh_vert;
    wp::array_t<wp::int32> mesh_graph;
    wp::array_t<wp::int32> mesh_polynum;
    wp::array_t<wp::int32> mesh_polyadr;
    wp::array_t<wp::vec_t<3, wp::float32>> mesh_polynormal;
    wp::array_t<wp::int32> mesh_polyvertadr;
    wp::array_t<wp::int32> mesh_polyvertnum;
    wp::array_t<wp::int32> mesh_polyvert;
    wp::array_t<wp::int32> mesh_polymapadr;
    wp::array_t<wp::int32> mesh_polymapnum;
    wp::array_t<wp::int32> mesh_polymap;
    wp::array_t<wp::vec_t<4, wp::float32>> hfield_size;
    wp::array_t<wp::int32> hfield_nrow;
    wp::array_t<wp::int32> hfield_ncol;
    wp::array_t<wp::int32> hfield_adr;
    wp::array_t<wp::float32> hfield_data;
    wp::array_t<wp::int32> pair_dim;
    wp::array_t<wp::vec_t<2, wp::float32>> pair_solref;
    wp::array_t<wp::vec_t<2, wp::float32>> pair_solreffriction;
    wp::array_t<wp::vec_t<5, wp::float32>> pair_solimp;
    wp::array_t<wp::float32> pair_margin;
    wp::array_t<wp::float32> pair_gap;
    wp::array_t<wp::float32> pair_adhesion;
    wp::array_t<wp::vec_t<5, wp::float32>> pair_friction;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> geom_xmat_in;
    wp::int32 naconmax_in;
    wp::int32 naccdmax_in;
    wp::array_t<wp::int32> ncollision_in;
    wp::array_t<wp::vec_t<2, wp::int32>> collision_pair_in;
    wp::array_t<wp::vec_t<2, wp::int32>> collision_pairid_in;
    wp::array_t<wp::int32> collision_worldid_in;
    wp::array_t<wp::vec_t<3, wp::float32>> epa_vert_in;
    wp::array_t<wp::int32> epa_vert_index_in;
    wp::array_t<wp::int32> epa_face_in;
    wp::array_t<wp::vec_t<3, wp::float32>> epa_pr_in;
    wp::array_t<wp::float32> epa_norm2_in;
    wp::array_t<wp::int32> epa_horizon_in;
    wp::array_t<wp::int32> nccd_in;
    wp::array_t<wp::float32> contact_dist_out;
    wp::array_t<wp::vec_t<3, wp::float32>> contact_pos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> contact_frame_out;
    wp::array_t<wp::float32> contact_includemargin_out;
    wp::array_t<wp::vec_t<5, wp::float32>> contact_friction_out;
    wp::array_t<wp::vec_t<2, wp::float32>> contact_solref_out;
    wp::array_t<wp::vec_t<2, wp::float32>> contact_solreffriction_out;
    wp::array_t<wp::vec_t<5, wp::float32>> contact_solimp_out;
    wp::array_t<wp::int32> contact_dim_out;
    wp::array_t<wp::vec_t<2, wp::int32>> contact_geom_out;
    wp::array_t<wp::int32> contact_efc_address_out;
    wp::array_t<wp::int32> contact_worldid_out;
    wp::array_t<wp::int32> contact_type_out;
    wp::array_t<wp::int32> contact_geomcollisionid_out;
    wp::array_t<wp::float32> contact_adhesion_out;
    wp::array_t<wp::int32> nacon_out;
    wp::array_t<wp::int32> overflow_out;
};


template <bool wp_linear_contiguous>
static void ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_opt_ccd_tolerance = _wp_args->opt_ccd_tolerance;
    wp::array_t<wp::int32> var_geom_type = _wp_args->geom_type;
    wp::array_t<wp::int32> var_geom_condim = _wp_args->geom_condim;
    wp::array_t<wp::int32> var_geom_dataid = _wp_args->geom_dataid;
    wp::array_t<wp::int32> var_geom_priority = _wp_args->geom_priority;
    wp::array_t<wp::float32> var_geom_solmix = _wp_args->geom_solmix;
    wp::array_t<wp::vec_t<2, wp::float32>> var_geom_solref = _wp_args->geom_solref;
    wp::array_t<wp::vec_t<5, wp::float32>> var_geom_solimp = _wp_args->geom_solimp;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size = _wp_args->geom_size;
    wp::array_t<wp::float32> var_geom_rbound = _wp_args->geom_rbound;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_friction = _wp_args->geom_friction;
    wp::array_t<wp::float32> var_geom_margin = _wp_args->geom_margin;
    wp::array_t<wp::float32> var_geom_gap = _wp_args->geom_gap;
    wp::array_t<wp::float32> var_geom_adhesion = _wp_args->geom_adhesion;
    wp::array_t<wp::int32> var_mesh_vertadr = _wp_args->mesh_vertadr;
    wp::array_t<wp::int32> var_mesh_vertnum = _wp_args->mesh_vertnum;
    wp::array_t<wp::int32> var_mesh_graphadr = _wp_args->mesh_graphadr;
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_vert = _wp_args->mesh_vert;
    wp::array_t<wp::int32> var_mesh_graph = _wp_args->mesh_graph;
    wp::array_t<wp::int32> var_mesh_polynum = _wp_args->mesh_polynum;
    wp::array_t<wp::int32> var_mesh_polyadr = _wp_args->mesh_polyadr;
    wp::array_t<wp::vec_t<3, wp::float32>> var_mesh_polynormal = _wp_args->mesh_polynormal;
    wp::array_t<wp::int32> var_mesh_polyvertadr = _wp_args->mesh_polyvertadr;
    wp::array_t<wp::int32> var_mesh_polyvertnum = _wp_args->mesh_polyvertnum;
    wp::array_t<wp::int32> var_mesh_polyvert = _wp_args->mesh_polyvert;
    wp::array_t<wp::int32> var_mesh_polymapadr = _wp_args->mesh_polymapadr;
    wp::array_t<wp::int32> var_mesh_polymapnum = _wp_args->mesh_polymapnum;
    wp::array_t<wp::int32> var_mesh_polymap = _wp_args->mesh_polymap;
    wp::array_t<wp::vec_t<4, wp::float32>> var_hfield_size = _wp_args->hfield_size;
    wp::array_t<wp::int32> var_hfield_nrow = _wp_args->hfield_nrow;
    wp::array_t<wp::int32> var_hfield_ncol = _wp_args->hfield_ncol;
    wp::array_t<wp::int32> var_hfield_adr = _wp_args->hfield_adr;
    wp::array_t<wp::float32> var_hfield_data = _wp_args->hfield_data;
    wp::array_t<wp::int32> var_pair_dim = _wp_args->pair_dim;
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solref = _wp_args->pair_solref;
    wp::array_t<wp::vec_t<2, wp::float32>> var_pair_solreffriction = _wp_args->pair_solreffriction;
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_solimp = _wp_args->pair_solimp;
    wp::array_t<wp::float32> var_pair_margin = _wp_args->pair_margin;
    wp::array_t<wp::float32> var_pair_gap = _wp_args->pair_gap;
    wp::array_t<wp::float32> var_pair_adhesion = _wp_args->pair_adhesion;
    wp::array_t<wp::vec_t<5, wp::float32>> var_pair_friction = _wp_args->pair_friction;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in = _wp_args->geom_xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in = _wp_args->geom_xmat_in;
    wp::int32 var_naconmax_in = _wp_args->naconmax_in;
    wp::int32 var_naccdmax_in = _wp_args->naccdmax_in;
    wp::array_t<wp::int32> var_ncollision_in = _wp_args->ncollision_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pair_in = _wp_args->collision_pair_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pairid_in = _wp_args->collision_pairid_in;
    wp::array_t<wp::int32> var_collision_worldid_in = _wp_args->collision_worldid_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_epa_vert_in = _wp_args->epa_vert_in;
    wp::array_t<wp::int32> var_epa_vert_index_in = _wp_args->epa_vert_index_in;
    wp::array_t<wp::int32> var_epa_face_in = _wp_args->epa_face_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_epa_pr_in = _wp_args->epa_pr_in;
    wp::array_t<wp::float32> var_epa_norm2_in = _wp_args->epa_norm2_in;
    wp::array_t<wp::int32> var_epa_horizon_in = _wp_args->epa_horizon_in;
    wp::array_t<wp::int32> var_nccd_in = _wp_args->nccd_in;
    wp::array_t<wp::float32> var_contact_dist_out = _wp_args->contact_dist_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_contact_pos_out = _wp_args->contact_pos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_out = _wp_args->contact_frame_out;
    wp::array_t<wp::float32> var_contact_includemargin_out = _wp_args->contact_includemargin_out;
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_out = _wp_args->contact_friction_out;
    wp::array_t<wp::vec_t<2, wp::float32>> var_contact_solref_out = _wp_args->contact_solref_out;
    wp::array_t<wp::vec_t<2, wp::float32>> var_contact_solreffriction_out = _wp_args->contact_solreffriction_out;
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_solimp_out = _wp_args->contact_solimp_out;
    wp::array_t<wp::int32> var_contact_dim_out = _wp_args->contact_dim_out;
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_geom_out = _wp_args->contact_geom_out;
    wp::array_t<wp::int32> var_contact_efc_address_out = _wp_args->contact_efc_address_out;
    wp::array_t<wp::int32> var_contact_worldid_out = _wp_args->contact_worldid_out;
    wp::array_t<wp::int32> var_contact_type_out = _wp_args->contact_type_out;
    wp::array_t<wp::int32> var_contact_geomcollisionid_out = _wp_args->contact_geomcollisionid_out;
    wp::array_t<wp::float32> var_contact_adhesion_out = _wp_args->contact_adhesion_out;
    wp::array_t<wp::int32> var_nacon_out = _wp_args->nacon_out;
    wp::array_t<wp::int32> var_overflow_out = _wp_args->overflow_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::vec_t<2, wp::int32>* var_6;
    wp::vec_t<2, wp::int32> var_7;
    const wp::int32 var_8 = 1;
    wp::vec_t<2, wp::int32> var_9;
    const wp::int32 var_10 = 0;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    bool var_14;
    wp::int32* var_15;
    const wp::int32 var_16 = 1;
    bool var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::int32* var_20;
    const wp::int32 var_21 = 3;
    bool var_22;
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    wp::int32* var_25;
    wp::int32 var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    bool var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    bool var_36;
    const wp::int32 var_37 = 13;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    bool var_40;
    const bool var_41 = true;
    const wp::str var_42 = "CCD overflow - please increase naccdmax beyond %u\nTo disable the print warning: m.opt.warn_overflow &= ~mjw.OverflowType.CCD (or = 0 for all)\n";
    const wp::int32 var_43 = 16;
    wp::int32 var_44;
    wp::vec_t<2, wp::int32> var_45;
    wp::float32 var_46;
    wp::float32 var_47;
    wp::int32 var_48;
    wp::vec_t<5, wp::float32> var_49;
    wp::vec_t<2, wp::float32> var_50;
    wp::vec_t<2, wp::float32> var_51;
    wp::vec_t<5, wp::float32> var_52;
    wp::float32 var_53;
    Geom_4022bfa7 var_54;
    Geom_4022bfa7 var_55;
    wp::vec_t<3, wp::float32>* var_56;
    wp::vec_t<3, wp::float32> var_57;
    const wp::int32 var_58 = 2;
    wp::vec_t<3, wp::float32> var_59;
    wp::mat_t<3, 3, wp::float32>* var_60;
    wp::mat_t<3, 3, wp::float32> var_61;
    const wp::int32 var_62 = 2;
    wp::mat_t<3, 3, wp::float32> var_63;
    wp::mat_t<3, 3, wp::float32> var_64;
    wp::vec_t<3, wp::float32>* var_65;
    wp::vec_t<3, wp::float32> var_66;
    wp::vec_t<3, wp::float32> var_67;
    wp::vec_t<3, wp::float32> var_68;
    wp::mat_t<3, 3, wp::float32>* var_69;
    wp::mat_t<3, 3, wp::float32> var_70;
    wp::mat_t<3, 3, wp::float32> var_71;
    const wp::float32 var_72 = 0.0;
    const wp::float32 var_73 = 0.0;
    const wp::float32 var_74 = 0.0;
    wp::vec_t<3, wp::float32> var_75;
    const wp::int32 var_76 = 3;
    wp::mat_t<3, 3, wp::float32> var_77;
    wp::shape_t* var_78;
    const wp::int32 var_79 = 0;
    wp::int32 var_80;
    wp::shape_t var_81;
    wp::int32 var_82;
    wp::int32* var_83;
    wp::int32 var_84;
    const wp::int32 var_85 = 2;
    wp::int32 var_86;
    wp::int32* var_87;
    wp::int32 var_88;
    const wp::int32 var_89 = 1;
    wp::int32 var_90;
    wp::int32* var_91;
    wp::int32 var_92;
    const wp::int32 var_93 = 1;
    wp::int32 var_94;
    wp::vec_t<4, wp::float32>* var_95;
    wp::vec_t<4, wp::float32> var_96;
    const wp::int32 var_97 = 1;
    wp::vec_t<4, wp::float32> var_98;
    const wp::float32 var_99 = 0.5;
    const wp::int32 var_100 = 1;
    wp::int32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::int32 var_104 = 0;
    wp::float32 var_105;
    wp::float32 var_106;
    const wp::float32 var_107 = 0.5;
    const wp::int32 var_108 = 1;
    wp::int32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    const wp::int32 var_112 = 1;
    wp::float32 var_113;
    wp::float32 var_114;
    const wp::int32 var_115 = 0;
    const wp::int32 var_116 = 0;
    wp::float32 var_117;
    wp::float32 var_118;
    wp::float32 var_119;
    wp::float32 var_120;
    wp::int32 var_121;
    wp::int32 var_122;
    const wp::int32 var_123 = 1;
    wp::int32 var_124;
    const wp::int32 var_125 = 0;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    wp::float32 var_129;
    wp::int32 var_130;
    wp::int32 var_131;
    const wp::int32 var_132 = 0;
    const wp::int32 var_133 = 1;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::int32 var_138;
    wp::int32 var_139;
    const wp::int32 var_140 = 1;
    wp::int32 var_141;
    const wp::int32 var_142 = 1;
    wp::float32 var_143;
    wp::float32 var_144;
    wp::float32 var_145;
    wp::float32 var_146;
    wp::int32 var_147;
    wp::int32 var_148;
    const wp::float32 var_149 = 2.0;
    const wp::int32 var_150 = 0;
    wp::float32 var_151;
    wp::float32 var_152;
    const wp::int32 var_153 = 1;
    wp::int32 var_154;
    wp::float32 var_155;
    wp::float32 var_156;
    const wp::float32 var_157 = 2.0;
    const wp::int32 var_158 = 1;
    wp::float32 var_159;
    wp::float32 var_160;
    const wp::int32 var_161 = 1;
    wp::int32 var_162;
    wp::float32 var_163;
    wp::float32 var_164;
    const wp::int32 var_165 = 1;
    const wp::int32 var_166 = 0;
    wp::vec_t<2, wp::int32> var_167;
    wp::mat_t<6, 3, wp::float32> var_168;
    const wp::int32 var_169 = 3;
    wp::float32 var_170;
    wp::float32 var_171;
    const wp::int32 var_172 = 0;
    const wp::int32 var_173 = 2;
    const wp::int32 var_174 = 3;
    wp::float32 var_175;
    wp::float32 var_176;
    const wp::int32 var_177 = 1;
    const wp::int32 var_178 = 2;
    const wp::int32 var_179 = 3;
    wp::float32 var_180;
    wp::float32 var_181;
    const wp::int32 var_182 = 2;
    const wp::int32 var_183 = 2;
    wp::int32* var_184;
    wp::int32 var_185;
    const wp::int32 var_186 = 1;
    wp::int32 var_187;
    wp::vec_t<50, wp::float32> var_188;
    wp::mat_t<50, 3, wp::float32> var_189;
    wp::mat_t<50, 3, wp::float32> var_190;
    const wp::float32 var_191 = 10000000000.0;
    wp::float32 var_192;
    wp::vec_t<3, wp::float32> var_193;
    wp::vec_t<3, wp::float32> var_194;
    const wp::int32 var_195 = -1;
    wp::int32 var_196;
    wp::array_t<wp::vec_t<3, wp::float32>> var_197;
    wp::array_t<wp::int32> var_198;
    wp::array_t<wp::int32> var_199;
    wp::array_t<wp::vec_t<3, wp::float32>> var_200;
    wp::array_t<wp::float32> var_201;
    wp::array_t<wp::int32> var_202;
    wp::vec_t<2, wp::int32>* var_203;
    wp::vec_t<2, wp::int32> var_204;
    const wp::int32 var_205 = 1;
    wp::vec_t<2, wp::int32> var_206;
    const wp::int32 var_207 = 0;
    wp::int32 var_208;
    const wp::int32 var_209 = 0;
    wp::int32 var_210;
    wp::range_t var_211;
    wp::int32 var_212;
    const wp::int32 var_213 = 0;
    bool var_214;
    const wp::int32 var_215 = 0;
    wp::float32 var_216;
    wp::float32 var_217;
    const wp::int32 var_218 = 0;
    wp::float32 var_219;
    wp::float32 var_220;
    wp::int32 var_221;
    wp::int32 var_222;
    wp::float32 var_223;
    wp::float32 var_224;
    const wp::int32 var_225 = 1;
    wp::float32 var_226;
    wp::float32 var_227;
    wp::int32 var_228;
    wp::int32 var_229;
    wp::int32 var_230;
    wp::int32 var_231;
    wp::int32 var_232;
    wp::float32* var_233;
    const wp::int32 var_234 = 2;
    wp::float32 var_235;
    wp::float32 var_236;
    const wp::int32 var_237 = 1;
    wp::float32 var_238;
    wp::float32 var_239;
    const wp::int32 var_240 = 1;
    wp::vec_t<3, wp::float32> var_241;
    const wp::int32 var_242 = 0;
    const wp::int32 var_243 = 2;
    wp::vec_t<3, wp::float32> var_244;
    const wp::int32 var_245 = 1;
    const wp::int32 var_246 = 4;
    wp::vec_t<3, wp::float32> var_247;
    const wp::int32 var_248 = 3;
    const wp::int32 var_249 = 5;
    wp::vec_t<3, wp::float32> var_250;
    const wp::int32 var_251 = 4;
    const wp::int32 var_252 = 2;
    const wp::int32 var_253 = 0;
    const wp::int32 var_254 = 5;
    const wp::int32 var_255 = 0;
    const wp::int32 var_256 = 2;
    const wp::int32 var_257 = 1;
    const wp::int32 var_258 = 5;
    const wp::int32 var_259 = 1;
    const wp::int32 var_260 = 5;
    const wp::int32 var_261 = 2;
    const wp::int32 var_262 = 1;
    wp::float32 var_263;
    wp::float32 var_264;
    const wp::int32 var_265 = 0;
    wp::float32 var_266;
    wp::float32 var_267;
    wp::int32 var_268;
    wp::int32 var_269;
    wp::float32 var_270;
    wp::float32 var_271;
    const wp::int32 var_272 = 1;
    wp::float32 var_273;
    wp::float32 var_274;
    wp::int32 var_275;
    wp::int32 var_276;
    wp::int32 var_277;
    wp::int32 var_278;
    wp::int32 var_279;
    wp::float32* var_280;
    const wp::int32 var_281 = 2;
    wp::float32 var_282;
    wp::float32 var_283;
    const wp::int32 var_284 = 1;
    wp::float32 var_285;
    wp::float32 var_286;
    const wp::int32 var_287 = 1;
    wp::vec_t<3, wp::float32> var_288;
    const wp::int32 var_289 = 0;
    const wp::int32 var_290 = 2;
    wp::vec_t<3, wp::float32> var_291;
    const wp::int32 var_292 = 1;
    const wp::int32 var_293 = 4;
    wp::vec_t<3, wp::float32> var_294;
    const wp::int32 var_295 = 3;
    const wp::int32 var_296 = 5;
    wp::vec_t<3, wp::float32> var_297;
    const wp::int32 var_298 = 4;
    const wp::int32 var_299 = 2;
    const wp::int32 var_300 = 0;
    const wp::int32 var_301 = 5;
    const wp::int32 var_302 = 0;
    const wp::int32 var_303 = 2;
    const wp::int32 var_304 = 1;
    const wp::int32 var_305 = 5;
    const wp::int32 var_306 = 1;
    const wp::int32 var_307 = 5;
    const wp::int32 var_308 = 2;
    const wp::int32 var_309 = 1;
    wp::int32 var_310;
    const wp::int32 var_311 = 1;
    wp::int32 var_312;
    wp::range_t var_313;
    wp::int32 var_314;
    const wp::int32 var_315 = 0;
    bool var_316;
    const wp::int32 var_317 = 2;
    wp::range_t var_318;
    wp::int32 var_319;
    const wp::int32 var_320 = 50;
    bool var_321;
    const wp::int32 var_322 = 1;
    wp::float32 var_323;
    wp::float32 var_324;
    const wp::int32 var_325 = 0;
    wp::float32 var_326;
    wp::float32 var_327;
    wp::int32 var_328;
    wp::int32 var_329;
    wp::float32 var_330;
    wp::float32 var_331;
    const wp::int32 var_332 = 1;
    wp::float32 var_333;
    wp::float32 var_334;
    wp::int32 var_335;
    wp::int32 var_336;
    wp::int32 var_337;
    wp::int32 var_338;
    wp::int32 var_339;
    wp::float32* var_340;
    const wp::int32 var_341 = 2;
    wp::float32 var_342;
    wp::float32 var_343;
    const wp::int32 var_344 = 1;
    wp::float32 var_345;
    wp::float32 var_346;
    const wp::int32 var_347 = 1;
    wp::vec_t<3, wp::float32> var_348;
    const wp::int32 var_349 = 0;
    const wp::int32 var_350 = 2;
    wp::vec_t<3, wp::float32> var_351;
    const wp::int32 var_352 = 1;
    const wp::int32 var_353 = 4;
    wp::vec_t<3, wp::float32> var_354;
    const wp::int32 var_355 = 3;
    const wp::int32 var_356 = 5;
    wp::vec_t<3, wp::float32> var_357;
    const wp::int32 var_358 = 4;
    const wp::int32 var_359 = 2;
    const wp::int32 var_360 = 0;
    const wp::int32 var_361 = 5;
    const wp::int32 var_362 = 0;
    const wp::int32 var_363 = 2;
    const wp::int32 var_364 = 1;
    const wp::int32 var_365 = 5;
    const wp::int32 var_366 = 1;
    const wp::int32 var_367 = 5;
    const wp::int32 var_368 = 2;
    bool var_369;
    const wp::int32 var_370 = 3;
    const wp::int32 var_371 = 2;
    wp::float32 var_372;
    bool var_373;
    const wp::int32 var_374 = 4;
    const wp::int32 var_375 = 2;
    wp::float32 var_376;
    bool var_377;
    const wp::int32 var_378 = 5;
    const wp::int32 var_379 = 2;
    wp::float32 var_380;
    bool var_381;
    wp::float32 var_382;
    wp::float32 var_383;
    wp::float32 var_384;
    wp::vec_t<3, wp::float32>* var_385;
    wp::mat_t<3, 3, wp::float32>* var_386;
    const wp::int32 var_387 = 0;
    wp::vec_t<3, wp::float32> var_388;
    const wp::int32 var_389 = 1;
    wp::vec_t<3, wp::float32> var_390;
    wp::vec_t<3, wp::float32> var_391;
    const wp::int32 var_392 = 2;
    wp::vec_t<3, wp::float32> var_393;
    wp::vec_t<3, wp::float32> var_394;
    const wp::int32 var_395 = 3;
    wp::vec_t<3, wp::float32> var_396;
    wp::vec_t<3, wp::float32> var_397;
    const wp::int32 var_398 = 4;
    wp::vec_t<3, wp::float32> var_399;
    wp::vec_t<3, wp::float32> var_400;
    const wp::int32 var_401 = 5;
    wp::vec_t<3, wp::float32> var_402;
    wp::vec_t<3, wp::float32> var_403;
    wp::vec_t<3, wp::float32> var_404;
    wp::mat_t<3, 3, wp::float32> var_405;
    const wp::float32 var_406 = 0.16666666666666666;
    wp::vec_t<3, wp::float32> var_407;
    wp::vec_t<3, wp::float32> var_408;
    wp::vec_t<3, wp::float32> var_409;
    wp::shape_t* var_410;
    const wp::int32 var_411 = 0;
    wp::int32 var_412;
    wp::shape_t var_413;
    wp::int32 var_414;
    wp::float32* var_415;
    const wp::float32 var_416 = 0.0;
    const wp::int32 var_417 = 35;
    const wp::int32 var_418 = 35;
    wp::vec_t<3, wp::float32>* var_419;
    const bool var_420 = true;
    wp::float32 var_421;
    wp::int32 var_422;
    wp::vec_t<3, wp::float32> var_423;
    wp::vec_t<3, wp::float32> var_424;
    wp::int32 var_425;
    const wp::int32 var_426 = 1;
    wp::float32 var_427;
    wp::vec_t<3, wp::float32> var_428;
    bool var_429;
    const wp::int32 var_430 = 0;
    bool var_431;
    wp::float32 var_432;
    bool var_433;
    wp::float32 var_434;
    wp::float32 var_435;
    wp::float32 var_436;
    const wp::float32 var_437 = 0.5;
    wp::vec_t<3, wp::float32> var_438;
    wp::vec_t<3, wp::float32> var_439;
    wp::vec_t<3, wp::float32> var_440;
    wp::vec_t<3, wp::float32> var_441;
    const wp::int32 var_442 = 0;
    wp::float32 var_443;
    const wp::int32 var_444 = 0;
    const wp::int32 var_445 = 1;
    wp::float32 var_446;
    const wp::int32 var_447 = 1;
    const wp::int32 var_448 = 2;
    wp::float32 var_449;
    const wp::int32 var_450 = 2;
    wp::vec_t<3, wp::float32> var_451;
    wp::mat_t<3, 3, wp::float32> var_452;
    const wp::int32 var_453 = 0;
    const wp::int32 var_454 = 0;
    wp::float32 var_455;
    const wp::int32 var_456 = 0;
    const wp::int32 var_457 = 1;
    wp::float32 var_458;
    const wp::int32 var_459 = 0;
    const wp::int32 var_460 = 2;
    wp::float32 var_461;
    wp::vec_t<3, wp::float32> var_462;
    wp::vec_t<3, wp::float32> var_463;
    const wp::int32 var_464 = 0;
    wp::float32 var_465;
    const wp::int32 var_466 = 0;
    const wp::int32 var_467 = 1;
    wp::float32 var_468;
    const wp::int32 var_469 = 1;
    const wp::int32 var_470 = 2;
    wp::float32 var_471;
    const wp::int32 var_472 = 2;
    bool var_473;
    wp::float32 var_474;
    wp::vec_t<3, wp::float32> var_475;
    wp::vec_t<3, wp::float32> var_476;
    wp::int32 var_477;
    wp::float32 var_478;
    wp::vec_t<3, wp::float32> var_479;
    wp::vec_t<3, wp::float32> var_480;
    wp::int32 var_481;
    const wp::int32 var_482 = 1;
    wp::int32 var_483;
    const wp::int32 var_484 = 0;
    bool var_485;
    const bool var_486 = true;
    const wp::str var_487 = "height field collision overflow, number of collisions >= %u - please adjust resolution: \ndecrease the number of hfield rows/cols or modify size of colliding geom\nTo disable the print warning: m.opt.warn_overflow &= ~mjw.OverflowType.HFIELD (or = 0 for all)\n";
    const wp::int32 var_488 = 32;
    const wp::int32 var_489 = 32;
    wp::int32 var_490;
    const wp::int32 var_491 = 0;
    bool var_492;
    const wp::int32 var_493 = 0;
    wp::mat_t<3, 3, wp::float32> var_494;
    wp::int32 var_495;
    const bool var_496 = true;
    const wp::float32 var_497 = 0.001;
    const wp::int32 var_498 = -1;
    wp::int32 var_499;
    const wp::float32 var_500 = -10000000000.0;
    wp::float32 var_501;
    wp::range_t var_502;
    wp::int32 var_503;
    bool var_504;
    const wp::int32 var_505 = 0;
    wp::float32 var_506;
    const wp::int32 var_507 = 1;
    wp::float32 var_508;
    const wp::int32 var_509 = 2;
    wp::float32 var_510;
    wp::vec_t<3, wp::float32> var_511;
    wp::vec_t<3, wp::float32> var_512;
    wp::float32 var_513;
    bool var_514;
    wp::int32 var_515;
    wp::float32 var_516;
    wp::int32 var_517;
    wp::float32 var_518;
    bool var_519;
    const wp::int32 var_520 = -1;
    bool var_521;
    bool var_522;
    const wp::float32 var_523 = 0.0;
    bool var_524;
    bool var_525;
    const wp::int32 var_526 = 0;
    wp::float32 var_527;
    const wp::int32 var_528 = 1;
    wp::float32 var_529;
    const wp::int32 var_530 = 2;
    wp::float32 var_531;
    wp::vec_t<3, wp::float32> var_532;
    const wp::int32 var_533 = 0;
    wp::float32 var_534;
    const wp::int32 var_535 = 1;
    wp::float32 var_536;
    const wp::int32 var_537 = 2;
    wp::float32 var_538;
    wp::vec_t<3, wp::float32> var_539;
    const wp::int32 var_540 = 1;
    wp::float32 var_541;
    wp::mat_t<3, 3, wp::float32> var_542;
    wp::int32 var_543;
    wp::vec_t<3, wp::float32> var_544;
    wp::vec_t<3, wp::float32> var_545;
    const wp::int32 var_546 = -1;
    wp::int32 var_547;
    const wp::float32 var_548 = -10000000000.0;
    wp::float32 var_549;
    wp::range_t var_550;
    wp::int32 var_551;
    bool var_552;
    bool var_553;
    bool var_554;
    const wp::int32 var_555 = 0;
    wp::float32 var_556;
    const wp::int32 var_557 = 1;
    wp::float32 var_558;
    const wp::int32 var_559 = 2;
    wp::float32 var_560;
    wp::vec_t<3, wp::float32> var_561;
    wp::vec_t<3, wp::float32> var_562;
    wp::float32 var_563;
    wp::float32 var_564;
    bool var_565;
    wp::int32 var_566;
    wp::float32 var_567;
    wp::int32 var_568;
    wp::float32 var_569;
    bool var_570;
    const wp::int32 var_571 = -1;
    bool var_572;
    bool var_573;
    const wp::float32 var_574 = 0.0;
    bool var_575;
    bool var_576;
    const wp::int32 var_577 = 0;
    wp::float32 var_578;
    const wp::int32 var_579 = 1;
    wp::float32 var_580;
    const wp::int32 var_581 = 2;
    wp::float32 var_582;
    wp::vec_t<3, wp::float32> var_583;
    const wp::int32 var_584 = 0;
    wp::float32 var_585;
    const wp::int32 var_586 = 1;
    wp::float32 var_587;
    const wp::int32 var_588 = 2;
    wp::float32 var_589;
    wp::vec_t<3, wp::float32> var_590;
    const wp::int32 var_591 = 2;
    wp::float32 var_592;
    wp::mat_t<3, 3, wp::float32> var_593;
    wp::int32 var_594;
    wp::vec_t<3, wp::float32> var_595;
    wp::vec_t<3, wp::float32> var_596;
    wp::vec_t<3, wp::float32> var_597;
    wp::vec_t<3, wp::float32> var_598;
    const wp::int32 var_599 = -1;
    wp::int32 var_600;
    const wp::float32 var_601 = -10000000000.0;
    wp::float32 var_602;
    wp::range_t var_603;
    wp::int32 var_604;
    bool var_605;
    bool var_606;
    bool var_607;
    bool var_608;
    const wp::int32 var_609 = 0;
    wp::float32 var_610;
    const wp::int32 var_611 = 1;
    wp::float32 var_612;
    const wp::int32 var_613 = 2;
    wp::float32 var_614;
    wp::vec_t<3, wp::float32> var_615;
    wp::vec_t<3, wp::float32> var_616;
    wp::float32 var_617;
    wp::float32 var_618;
    wp::vec_t<3, wp::float32> var_619;
    wp::float32 var_620;
    wp::float32 var_621;
    wp::float32 var_622;
    bool var_623;
    wp::int32 var_624;
    wp::float32 var_625;
    wp::int32 var_626;
    wp::float32 var_627;
    bool var_628;
    const wp::int32 var_629 = -1;
    bool var_630;
    bool var_631;
    const wp::float32 var_632 = 0.0;
    bool var_633;
    bool var_634;
    const wp::int32 var_635 = 0;
    wp::float32 var_636;
    const wp::int32 var_637 = 1;
    wp::float32 var_638;
    const wp::int32 var_639 = 2;
    wp::float32 var_640;
    wp::vec_t<3, wp::float32> var_641;
    const wp::int32 var_642 = 0;
    wp::float32 var_643;
    const wp::int32 var_644 = 1;
    wp::float32 var_645;
    const wp::int32 var_646 = 2;
    wp::float32 var_647;
    wp::vec_t<3, wp::float32> var_648;
    const wp::int32 var_649 = 3;
    wp::float32 var_650;
    wp::mat_t<3, 3, wp::float32> var_651;
    wp::int32 var_652;
    //---------
    // forward
    // def ccd_hfield_kernel(                                                                 <L 177>
    // collisionid = wp.tid()                                                                 <L 257>
    var_0 = builtin_tid1d();
    // if collisionid >= ncollision_in[0]:                                                    <L 258>
    var_2 = wp::address(var_ncollision_in, var_1);
    var_5 = wp::load(var_2, var_ncollision_in, var_4);
    var_3 = (var_0 >= var_5);
    if (var_3) {
        // return                                                                             <L 259>
        return;
    }
    // geoms = collision_pair_in[collisionid]                                                 <L 261>
    var_6 = wp::address(var_collision_pair_in, var_0);
    var_9 = wp::load(var_6, var_collision_pair_in, var_8);
    var_7 = wp::copy(var_9);
    // g1 = geoms[0]                                                                          <L 262>
    var_11 = wp::extract(var_7, var_10);
    // g2 = geoms[1]                                                                          <L 263>
    var_13 = wp::extract(var_7, var_12);
    // if geom_type[g1] != geomtype1 or geom_type[g2] != geomtype2:                           <L 265>
    var_15 = wp::address(var_geom_type, var_11);
    var_19 = wp::load(var_15, var_geom_type, var_18);
    var_17 = (var_19 != var_16);
    var_14 = var_17;
    if (!var_14) {
        var_20 = wp::address(var_geom_type, var_13);
        var_24 = wp::load(var_20, var_geom_type, var_23);
        var_22 = (var_24 != var_21);
        var_14 = var_14 || var_22;
    }
    if (var_14) {
        // return                                                                             <L 266>
        return;
    }
    // worldid = collision_worldid_in[collisionid]                                            <L 268>
    var_25 = wp::address(var_collision_worldid_in, var_0);
    var_28 = wp::load(var_25, var_collision_worldid_in, var_27);
    var_26 = wp::copy(var_28);
    // no_hf_collision, xmin, xmax, ymin, ymax, zmin, zmax = _hfield_filter(                  <L 271>
    // geom_type,                                                                             <L 272>
    // geom_dataid,                                                                           <L 273>
    // geom_size,                                                                             <L 274>
    // geom_rbound,                                                                           <L 275>
    // geom_margin,                                                                           <L 276>
    // mesh_vertadr,                                                                          <L 277>
    // mesh_vertnum,                                                                          <L 278>
    // mesh_graphadr,                                                                         <L 279>
    // mesh_vert,                                                                             <L 280>
    // mesh_graph,                                                                            <L 281>
    // hfield_size,                                                                           <L 282>
    // geom_xpos_in,                                                                          <L 283>
    // geom_xmat_in,                                                                          <L 284>
    // worldid,                                                                               <L 285>
    // g1,                                                                                    <L 286>
    // g2,                                                                                    <L 287>
    _hfield_filter_0(var_geom_type, var_geom_dataid, var_geom_size, var_geom_rbound, var_geom_margin, var_mesh_vertadr, var_mesh_vertnum, var_mesh_graphadr, var_mesh_vert, var_mesh_graph, var_hfield_size, var_geom_xpos_in, var_geom_xmat_in, var_26, var_11, var_13, var_29, var_30, var_31, var_32, var_33, var_34, var_35);
    // if no_hf_collision:                                                                    <L 289>
    var_36 = wp::copy(var_29);
    if (var_36) {
        // return                                                                             <L 290>
        return;
    }
    // ccdid = wp.atomic_add(nccd_in, wp.static(geomgeomid), 1)  # kernel_analyzer: ignore[atomic]       <L 292>
    var_39 = wp::atomic_add(var_nccd_in, var_37, var_38);
    // if ccdid >= naccdmax_in:                                                               <L 293>
    var_40 = (var_39 >= var_naccdmax_in);
    if (var_40) {
        // if wp.static(bool(warn_overflow & OverflowType.CCD)):                              <L 294>
        // wp.printf(                                                                         <L 295>
        // "CCD overflow - please increase naccdmax beyond %u\n"                              <L 296>
        // naccdmax_in,                                                                       <L 298>
        printf(var_42, var_naccdmax_in);
        // wp.atomic_or(overflow_out, worldid, wp.static(OverflowType.CCD))                   <L 300>
        var_44 = wp::atomic_or(var_overflow_out, var_26, var_43);
        // return                                                                             <L 301>
        return;
    }
    // _, margin, gap, condim, friction, solref, solreffriction, solimp, adhesion = contact_params(       <L 303>
    // geom_condim,                                                                           <L 304>
    // geom_priority,                                                                         <L 305>
    // geom_solmix,                                                                           <L 306>
    // geom_solref,                                                                           <L 307>
    // geom_solimp,                                                                           <L 308>
    // geom_friction,                                                                         <L 309>
    // geom_margin,                                                                           <L 310>
    // geom_gap,                                                                              <L 311>
    // geom_adhesion,                                                                         <L 312>
    // pair_dim,                                                                              <L 313>
    // pair_solref,                                                                           <L 314>
    // pair_solreffriction,                                                                   <L 315>
    // pair_solimp,                                                                           <L 316>
    // pair_margin,                                                                           <L 317>
    // pair_gap,                                                                              <L 318>
    // pair_adhesion,                                                                         <L 319>
    // pair_friction,                                                                         <L 320>
    // collision_pair_in,                                                                     <L 321>
    // collision_pairid_in,                                                                   <L 322>
    // collisionid,                                                                           <L 323>
    // worldid,                                                                               <L 324>
    contact_params_0(var_geom_condim, var_geom_priority, var_geom_solmix, var_geom_solref, var_geom_solimp, var_geom_friction, var_geom_margin, var_geom_gap, var_geom_adhesion, var_pair_dim, var_pair_solref, var_pair_solreffriction, var_pair_solimp, var_pair_margin, var_pair_gap, var_pair_adhesion, var_pair_friction, var_collision_pair_in, var_collision_pairid_in, var_0, var_26, var_45, var_46, var_47, var_48, var_49, var_50, var_51, var_52, var_53);
    // geom1, geom2 = geom_collision_pair(                                                    <L 327>
    // geom_type,                                                                             <L 328>
    // geom_dataid,                                                                           <L 329>
    // geom_size,                                                                             <L 330>
    // mesh_vertadr,                                                                          <L 331>
    // mesh_vertnum,                                                                          <L 332>
    // mesh_graphadr,                                                                         <L 333>
    // mesh_vert,                                                                             <L 334>
    // mesh_graph,                                                                            <L 335>
    // mesh_polynum,                                                                          <L 336>
    // mesh_polyadr,                                                                          <L 337>
    // mesh_polynormal,                                                                       <L 338>
    // mesh_polyvertadr,                                                                      <L 339>
    // mesh_polyvertnum,                                                                      <L 340>
    // mesh_polyvert,                                                                         <L 341>
    // mesh_polymapadr,                                                                       <L 342>
    // mesh_polymapnum,                                                                       <L 343>
    // mesh_polymap,                                                                          <L 344>
    // geom_xpos_in,                                                                          <L 345>
    // geom_xmat_in,                                                                          <L 346>
    // geoms,                                                                                 <L 347>
    // worldid,                                                                               <L 348>
    geom_collision_pair_0(var_geom_type, var_geom_dataid, var_geom_size, var_mesh_vertadr, var_mesh_vertnum, var_mesh_graphadr, var_mesh_vert, var_mesh_graph, var_mesh_polynum, var_mesh_polyadr, var_mesh_polynormal, var_mesh_polyvertadr, var_mesh_polyvertnum, var_mesh_polyvert, var_mesh_polymapadr, var_mesh_polymapnum, var_mesh_polymap, var_geom_xpos_in, var_geom_xmat_in, var_7, var_26, var_54, var_55);
    // hf_pos = geom_xpos_in[worldid, g1]                                                     <L 352>
    var_56 = wp::address(var_geom_xpos_in, var_26, var_11);
    var_59 = wp::load(var_56, var_geom_xpos_in, var_58);
    var_57 = wp::copy(var_59);
    // hf_mat = geom_xmat_in[worldid, g1]                                                     <L 353>
    var_60 = wp::address(var_geom_xmat_in, var_26, var_11);
    var_63 = wp::load(var_60, var_geom_xmat_in, var_62);
    var_61 = wp::copy(var_63);
    // hf_matT = wp.transpose(hf_mat)                                                         <L 354>
    var_64 = wp::transpose(var_61);
    // geom2.pos = hf_matT @ (geom2.pos - hf_pos)                                             <L 356>
    var_65 = &((var_55).pos);
    var_67 = wp::load(var_65);
    var_66 = wp::sub(var_67, var_57);
    var_68 = wp::mul(var_64, var_66);
    var_55.pos = var_68;
    // geom2.rot = hf_matT @ geom2.rot                                                        <L 357>
    var_69 = &((var_55).rot);
    var_71 = wp::load(var_69);
    var_70 = wp::mul(var_64, var_71);
    var_55.rot = var_70;
    // geom1.pos = wp.vec3(0.0, 0.0, 0.0)                                                     <L 360>
    var_75 = wp::vec_t<3, wp::float32>(var_72, var_73, var_74);
    var_54.pos = var_75;
    // geom1.rot = wp.identity(n=3, dtype=float)                                              <L 361>
    var_77 = wp::identity<3, wp::float32>();
    var_54.rot = var_77;
    // geom1_dataid = geom_dataid[worldid % geom_dataid.shape[0], g1]                         <L 364>
    var_78 = &(var_geom_dataid.shape);
    var_81 = wp::load(var_78);
    var_80 = wp::extract(var_81, var_79);
    var_82 = wp::mod(var_26, var_80);
    var_83 = wp::address(var_geom_dataid, var_82, var_11);
    var_86 = wp::load(var_83, var_geom_dataid, var_85);
    var_84 = wp::copy(var_86);
    // nrow = hfield_nrow[geom1_dataid]                                                       <L 367>
    var_87 = wp::address(var_hfield_nrow, var_84);
    var_90 = wp::load(var_87, var_hfield_nrow, var_89);
    var_88 = wp::copy(var_90);
    // ncol = hfield_ncol[geom1_dataid]                                                       <L 368>
    var_91 = wp::address(var_hfield_ncol, var_84);
    var_94 = wp::load(var_91, var_hfield_ncol, var_93);
    var_92 = wp::copy(var_94);
    // size = hfield_size[geom1_dataid]                                                       <L 369>
    var_95 = wp::address(var_hfield_size, var_84);
    var_98 = wp::load(var_95, var_hfield_size, var_97);
    var_96 = wp::copy(var_98);
    // x_scale = 0.5 * float(ncol - 1) / size[0]                                              <L 372>
    var_101 = wp::sub(var_92, var_100);
    var_102 = wp::float(var_101);
    var_103 = wp::mul(var_99, var_102);
    var_105 = wp::extract(var_96, var_104);
    var_106 = wp::div(var_103, var_105);
    // y_scale = 0.5 * float(nrow - 1) / size[1]                                              <L 373>
    var_109 = wp::sub(var_88, var_108);
    var_110 = wp::float(var_109);
    var_111 = wp::mul(var_107, var_110);
    var_113 = wp::extract(var_96, var_112);
    var_114 = wp::div(var_111, var_113);
    // cmin = wp.max(0, int(wp.floor((xmin + size[0]) * x_scale)))                            <L 374>
    var_117 = wp::extract(var_96, var_116);
    var_118 = wp::add(var_30, var_117);
    var_119 = wp::mul(var_118, var_106);
    var_120 = wp::floor(var_119);
    var_121 = wp::int(var_120);
    var_122 = wp::max(var_115, var_121);
    // cmax = wp.min(ncol - 1, int(wp.ceil((xmax + size[0]) * x_scale)))                      <L 375>
    var_124 = wp::sub(var_92, var_123);
    var_126 = wp::extract(var_96, var_125);
    var_127 = wp::add(var_31, var_126);
    var_128 = wp::mul(var_127, var_106);
    var_129 = wp::ceil(var_128);
    var_130 = wp::int(var_129);
    var_131 = wp::min(var_124, var_130);
    // rmin = wp.max(0, int(wp.floor((ymin + size[1]) * y_scale)))                            <L 376>
    var_134 = wp::extract(var_96, var_133);
    var_135 = wp::add(var_32, var_134);
    var_136 = wp::mul(var_135, var_114);
    var_137 = wp::floor(var_136);
    var_138 = wp::int(var_137);
    var_139 = wp::max(var_132, var_138);
    // rmax = wp.min(nrow - 1, int(wp.ceil((ymax + size[1]) * y_scale)))                      <L 377>
    var_141 = wp::sub(var_88, var_140);
    var_143 = wp::extract(var_96, var_142);
    var_144 = wp::add(var_33, var_143);
    var_145 = wp::mul(var_144, var_114);
    var_146 = wp::ceil(var_145);
    var_147 = wp::int(var_146);
    var_148 = wp::min(var_141, var_147);
    // dx = (2.0 * size[0]) / float(ncol - 1)                                                 <L 379>
    var_151 = wp::extract(var_96, var_150);
    var_152 = wp::mul(var_149, var_151);
    var_154 = wp::sub(var_92, var_153);
    var_155 = wp::float(var_154);
    var_156 = wp::div(var_152, var_155);
    // dy = (2.0 * size[1]) / float(nrow - 1)                                                 <L 380>
    var_159 = wp::extract(var_96, var_158);
    var_160 = wp::mul(var_157, var_159);
    var_162 = wp::sub(var_88, var_161);
    var_163 = wp::float(var_162);
    var_164 = wp::div(var_160, var_163);
    // dr = wp.vec2i(1, 0)                                                                    <L 381>
    var_167 = wp::vec_t<2, wp::int32>(var_165, var_166);
    // prism = mat63()                                                                        <L 383>
    var_168 = wp::mat_t<6, 3, wp::float32>();
    // prism[0, 2] = -size[3]                                                                 <L 386>
    var_170 = wp::extract(var_96, var_169);
    var_171 = wp::neg(var_170);
    wp::assign_inplace(var_168, var_172, var_173, var_171);
    // prism[1, 2] = -size[3]                                                                 <L 387>
    var_175 = wp::extract(var_96, var_174);
    var_176 = wp::neg(var_175);
    wp::assign_inplace(var_168, var_177, var_178, var_176);
    // prism[2, 2] = -size[3]                                                                 <L 388>
    var_180 = wp::extract(var_96, var_179);
    var_181 = wp::neg(var_180);
    wp::assign_inplace(var_168, var_182, var_183, var_181);
    // adr = hfield_adr[geom1_dataid]                                                         <L 390>
    var_184 = wp::address(var_hfield_adr, var_84);
    var_187 = wp::load(var_184, var_hfield_adr, var_186);
    var_185 = wp::copy(var_187);
    // hfield_contact_dist = vec_maxconpair()                                                 <L 392>
    var_188 = wp::vec_t<50, wp::float32>();
    // hfield_contact_pos = mat_maxconpair()                                                  <L 393>
    var_189 = wp::mat_t<50, 3, wp::float32>();
    // hfield_contact_normal = mat_maxconpair()                                               <L 394>
    var_190 = wp::mat_t<50, 3, wp::float32>();
    // min_dist = float(MJ_MAXVAL)                                                            <L 395>
    var_192 = wp::float(var_191);
    // min_normal = wp.vec3(MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL)                                  <L 396>
    var_193 = wp::vec_t<3, wp::float32>(var_191, var_191, var_191);
    // min_pos = wp.vec3(MJ_MAXVAL, MJ_MAXVAL, MJ_MAXVAL)                                     <L 397>
    var_194 = wp::vec_t<3, wp::float32>(var_191, var_191, var_191);
    // min_id = int(-1)                                                                       <L 398>
    var_196 = wp::int(var_195);
    // geom2.margin = margin                                                                  <L 401>
    var_55.margin = var_46;
    // epa_vert = epa_vert_in[ccdid]                                                          <L 404>
    var_197 = wp::view(var_epa_vert_in, var_39);
    // epa_vert_index = epa_vert_index_in[ccdid]                                              <L 405>
    var_198 = wp::view(var_epa_vert_index_in, var_39);
    // epa_face = epa_face_in[ccdid]                                                          <L 406>
    var_199 = wp::view(var_epa_face_in, var_39);
    // epa_pr = epa_pr_in[ccdid]                                                              <L 407>
    var_200 = wp::view(var_epa_pr_in, var_39);
    // epa_norm2 = epa_norm2_in[ccdid]                                                        <L 408>
    var_201 = wp::view(var_epa_norm2_in, var_39);
    // epa_horizon = epa_horizon_in[ccdid]                                                    <L 409>
    var_202 = wp::view(var_epa_horizon_in, var_39);
    // collision_pairid = collision_pairid_in[collisionid]                                    <L 411>
    var_203 = wp::address(var_collision_pairid_in, var_0);
    var_206 = wp::load(var_203, var_collision_pairid_in, var_205);
    var_204 = wp::copy(var_206);
    // count = int(0)                                                                         <L 414>
    var_208 = wp::int(var_207);
    // noverflow = int(0)                                                                     <L 415>
    var_210 = wp::int(var_209);
    // for r in range(rmin, rmax):                                                            <L 416>
    var_211 = wp::range(var_139, var_148);
    start_for_4:;
        if (iter_cmp(var_211) == 0) goto end_for_4;
        var_212 = wp::iter_next(var_211);
        // if noverflow > 0:                                                                  <L 417>
        var_214 = (var_210 > var_213);
        if (var_214) {
            // break                                                                          <L 418>
            goto end_for_4;
        }
        // for init_i in range(2):                                                            <L 421>
        // x = dx * float(cmin) - size[0]                                                     <L 422>
        var_216 = wp::float(var_122);
        var_217 = wp::mul(var_156, var_216);
        var_219 = wp::extract(var_96, var_218);
        var_220 = wp::sub(var_217, var_219);
        // y = dy * float(r + dr[init_i]) - size[1]                                           <L 423>
        var_221 = wp::extract(var_167, var_215);
        var_222 = wp::add(var_212, var_221);
        var_223 = wp::float(var_222);
        var_224 = wp::mul(var_164, var_223);
        var_226 = wp::extract(var_96, var_225);
        var_227 = wp::sub(var_224, var_226);
        // z = hfield_data[adr + (r + dr[init_i]) * ncol + cmin] * size[2] + margin           <L 424>
        var_228 = wp::extract(var_167, var_215);
        var_229 = wp::add(var_212, var_228);
        var_230 = wp::mul(var_229, var_92);
        var_231 = wp::add(var_185, var_230);
        var_232 = wp::add(var_231, var_122);
        var_233 = wp::address(var_hfield_data, var_232);
        var_235 = wp::extract(var_96, var_234);
        var_238 = wp::load(var_233, var_hfield_data, var_237);
        var_236 = wp::mul(var_238, var_235);
        var_239 = wp::add(var_236, var_46);
        // prism[0] = prism[1]                                                                <L 426>
        var_241 = wp::extract(var_168, var_240);
        wp::assign_inplace(var_168, var_242, var_241);
        // prism[1] = prism[2]                                                                <L 427>
        var_244 = wp::extract(var_168, var_243);
        wp::assign_inplace(var_168, var_245, var_244);
        // prism[3] = prism[4]                                                                <L 428>
        var_247 = wp::extract(var_168, var_246);
        wp::assign_inplace(var_168, var_248, var_247);
        // prism[4] = prism[5]                                                                <L 429>
        var_250 = wp::extract(var_168, var_249);
        wp::assign_inplace(var_168, var_251, var_250);
        // prism[2, 0] = x                                                                    <L 431>
        wp::assign_inplace(var_168, var_252, var_253, var_220);
        // prism[5, 0] = x                                                                    <L 432>
        wp::assign_inplace(var_168, var_254, var_255, var_220);
        // prism[2, 1] = y                                                                    <L 433>
        wp::assign_inplace(var_168, var_256, var_257, var_227);
        // prism[5, 1] = y                                                                    <L 434>
        wp::assign_inplace(var_168, var_258, var_259, var_227);
        // prism[5, 2] = z                                                                    <L 435>
        wp::assign_inplace(var_168, var_260, var_261, var_239);
        // x = dx * float(cmin) - size[0]                                                     <L 422>
        var_263 = wp::float(var_122);
        var_264 = wp::mul(var_156, var_263);
        var_266 = wp::extract(var_96, var_265);
        var_267 = wp::sub(var_264, var_266);
        // y = dy * float(r + dr[init_i]) - size[1]                                           <L 423>
        var_268 = wp::extract(var_167, var_262);
        var_269 = wp::add(var_212, var_268);
        var_270 = wp::float(var_269);
        var_271 = wp::mul(var_164, var_270);
        var_273 = wp::extract(var_96, var_272);
        var_274 = wp::sub(var_271, var_273);
        // z = hfield_data[adr + (r + dr[init_i]) * ncol + cmin] * size[2] + margin           <L 424>
        var_275 = wp::extract(var_167, var_262);
        var_276 = wp::add(var_212, var_275);
        var_277 = wp::mul(var_276, var_92);
        var_278 = wp::add(var_185, var_277);
        var_279 = wp::add(var_278, var_122);
        var_280 = wp::address(var_hfield_data, var_279);
        var_282 = wp::extract(var_96, var_281);
        var_285 = wp::load(var_280, var_hfield_data, var_284);
        var_283 = wp::mul(var_285, var_282);
        var_286 = wp::add(var_283, var_46);
        // prism[0] = prism[1]                                                                <L 426>
        var_288 = wp::extract(var_168, var_287);
        wp::assign_inplace(var_168, var_289, var_288);
        // prism[1] = prism[2]                                                                <L 427>
        var_291 = wp::extract(var_168, var_290);
        wp::assign_inplace(var_168, var_292, var_291);
        // prism[3] = prism[4]                                                                <L 428>
        var_294 = wp::extract(var_168, var_293);
        wp::assign_inplace(var_168, var_295, var_294);
        // prism[4] = prism[5]                                                                <L 429>
        var_297 = wp::extract(var_168, var_296);
        wp::assign_inplace(var_168, var_298, var_297);
        // prism[2, 0] = x                                                                    <L 431>
        wp::assign_inplace(var_168, var_299, var_300, var_267);
        // prism[5, 0] = x                                                                    <L 432>
        wp::assign_inplace(var_168, var_301, var_302, var_267);
        // prism[2, 1] = y                                                                    <L 433>
        wp::assign_inplace(var_168, var_303, var_304, var_274);
        // prism[5, 1] = y                                                                    <L 434>
        wp::assign_inplace(var_168, var_305, var_306, var_274);
        // prism[5, 2] = z                                                                    <L 435>
        wp::assign_inplace(var_168, var_307, var_308, var_286);
        // for c in range(cmin + 1, cmax + 1):                                                <L 437>
        var_310 = wp::add(var_122, var_309);
        var_312 = wp::add(var_131, var_311);
        var_313 = wp::range(var_310, var_312);
        start_for_6:;
            if (iter_cmp(var_313) == 0) goto end_for_6;
            var_314 = wp::iter_next(var_313);
            // if noverflow > 0:                                                              <L 438>
            var_316 = (var_210 > var_315);
            if (var_316) {
                // break                                                                      <L 439>
                goto end_for_6;
            }
            // for i in range(2):                                                             <L 442>
            var_318 = wp::range(var_317);
            start_for_8:;
                if (iter_cmp(var_318) == 0) goto end_for_8;
                var_319 = wp::iter_next(var_318);
                // if count >= MJ_MAXCONPAIR:                                                 <L 443>
                var_321 = (var_208 >= var_320);
                if (var_321) {
                    // noverflow = 1                                                          <L 444>
                    // break                                                                  <L 445>
                    wp::assign(var_210, var_322);
                    goto end_for_8;
                }
                // x = dx * float(c) - size[0]                                                <L 448>
                var_323 = wp::float(var_314);
                var_324 = wp::mul(var_156, var_323);
                var_326 = wp::extract(var_96, var_325);
                var_327 = wp::sub(var_324, var_326);
                // y = dy * float(r + dr[i]) - size[1]                                        <L 449>
                var_328 = wp::extract(var_167, var_319);
                var_329 = wp::add(var_212, var_328);
                var_330 = wp::float(var_329);
                var_331 = wp::mul(var_164, var_330);
                var_333 = wp::extract(var_96, var_332);
                var_334 = wp::sub(var_331, var_333);
                // z = hfield_data[adr + (r + dr[i]) * ncol + c] * size[2] + margin           <L 450>
                var_335 = wp::extract(var_167, var_319);
                var_336 = wp::add(var_212, var_335);
                var_337 = wp::mul(var_336, var_92);
                var_338 = wp::add(var_185, var_337);
                var_339 = wp::add(var_338, var_314);
                var_340 = wp::address(var_hfield_data, var_339);
                var_342 = wp::extract(var_96, var_341);
                var_345 = wp::load(var_340, var_hfield_data, var_344);
                var_343 = wp::mul(var_345, var_342);
                var_346 = wp::add(var_343, var_46);
                // prism[0] = prism[1]                                                        <L 452>
                var_348 = wp::extract(var_168, var_347);
                wp::assign_inplace(var_168, var_349, var_348);
                // prism[1] = prism[2]                                                        <L 453>
                var_351 = wp::extract(var_168, var_350);
                wp::assign_inplace(var_168, var_352, var_351);
                // prism[3] = prism[4]                                                        <L 454>
                var_354 = wp::extract(var_168, var_353);
                wp::assign_inplace(var_168, var_355, var_354);
                // prism[4] = prism[5]                                                        <L 455>
                var_357 = wp::extract(var_168, var_356);
                wp::assign_inplace(var_168, var_358, var_357);
                // prism[2, 0] = x                                                            <L 457>
                wp::assign_inplace(var_168, var_359, var_360, var_327);
                // prism[5, 0] = x                                                            <L 458>
                wp::assign_inplace(var_168, var_361, var_362, var_327);
                // prism[2, 1] = y                                                            <L 459>
                wp::assign_inplace(var_168, var_363, var_364, var_334);
                // prism[5, 1] = y                                                            <L 460>
                wp::assign_inplace(var_168, var_365, var_366, var_334);
                // prism[5, 2] = z                                                            <L 461>
                wp::assign_inplace(var_168, var_367, var_368, var_346);
                // if prism[3, 2] < zmin and prism[4, 2] < zmin and prism[5, 2] < zmin:       <L 464>
                var_372 = wp::extract(var_168, var_370, var_371);
                var_373 = (var_372 < var_34);
                var_369 = var_373;
                if (var_369) {
                    var_376 = wp::extract(var_168, var_374, var_375);
                    var_377 = (var_376 < var_34);
                    var_369 = var_369 && var_377;
                }
                if (var_369) {
                    var_380 = wp::extract(var_168, var_378, var_379);
                    var_381 = (var_380 < var_34);
                    var_369 = var_369 && var_381;
                }
                if (var_369) {
                    // continue                                                               <L 465>
                    wp::assign(var_267, var_327);
                    wp::assign(var_274, var_334);
                    wp::assign(var_286, var_346);
                    goto start_for_8;
                }
                var_382 = wp::where(var_369, var_267, var_327);
                var_383 = wp::where(var_369, var_274, var_334);
                var_384 = wp::where(var_369, var_286, var_346);
                // geom1.polyvert = prism                                                     <L 467>
                var_54.polyvert = var_168;
                // x1 = geom1.pos + geom1.rot @ (prism[0] + prism[1] + prism[2] + prism[3] + prism[4] + prism[5]) * wp.static(1.0 / 6.0)       <L 470>
                var_385 = &((var_54).pos);
                var_386 = &((var_54).rot);
                var_388 = wp::extract(var_168, var_387);
                var_390 = wp::extract(var_168, var_389);
                var_391 = wp::add(var_388, var_390);
                var_393 = wp::extract(var_168, var_392);
                var_394 = wp::add(var_391, var_393);
                var_396 = wp::extract(var_168, var_395);
                var_397 = wp::add(var_394, var_396);
                var_399 = wp::extract(var_168, var_398);
                var_400 = wp::add(var_397, var_399);
                var_402 = wp::extract(var_168, var_401);
                var_403 = wp::add(var_400, var_402);
                var_405 = wp::load(var_386);
                var_404 = wp::mul(var_405, var_403);
                var_407 = wp::mul(var_404, var_406);
                var_409 = wp::load(var_385);
                var_408 = wp::add(var_409, var_407);
                // dist, ncontact, w1, w2, idx = ccd(                                         <L 472>
                // opt_ccd_tolerance[worldid % opt_ccd_tolerance.shape[0]],                   <L 473>
                var_410 = &(var_opt_ccd_tolerance.shape);
                var_413 = wp::load(var_410);
                var_412 = wp::extract(var_413, var_411);
                var_414 = wp::mod(var_26, var_412);
                var_415 = wp::address(var_opt_ccd_tolerance, var_414);
                // 0.0,                                                                       <L 474>
                // gjk_iterations,                                                            <L 475>
                // epa_iterations,                                                            <L 476>
                // geom1,                                                                     <L 477>
                // geom2,                                                                     <L 478>
                // geomtype1,                                                                 <L 479>
                // geomtype2,                                                                 <L 480>
                // x1,                                                                        <L 481>
                // geom2.pos,                                                                 <L 482>
                var_419 = &((var_55).pos);
                // epa_vert,                                                                  <L 483>
                // epa_vert_index,                                                            <L 484>
                // epa_face,                                                                  <L 485>
                // epa_pr,                                                                    <L 486>
                // epa_norm2,                                                                 <L 487>
                // epa_horizon,                                                               <L 488>
                // wp.static(bool(warn_overflow & OverflowType.EPA_HORIZON)),                 <L 489>
                // worldid,                                                                   <L 490>
                // overflow_out,                                                              <L 491>
                var_427 = wp::load(var_415, var_opt_ccd_tolerance, var_426);
                var_428 = wp::load(var_419);
                ccd_0(var_427, var_416, var_417, var_418, var_54, var_55, var_16, var_21, var_408, var_428, var_197, var_198, var_199, var_200, var_201, var_202, var_420, var_26, var_overflow_out, var_421, var_422, var_423, var_424, var_425);
                // if ncontact == 0 or dist >= margin + gap:                                  <L 495>
                var_431 = (var_422 == var_430);
                var_429 = var_431;
                if (!var_429) {
                    var_432 = wp::add(var_46, var_47);
                    var_433 = (var_421 >= var_432);
                    var_429 = var_429 || var_433;
                }
                if (var_429) {
                    // continue                                                               <L 496>
                    wp::assign(var_267, var_382);
                    wp::assign(var_274, var_383);
                    wp::assign(var_286, var_384);
                    goto start_for_8;
                }
                var_434 = wp::where(var_429, var_267, var_382);
                var_435 = wp::where(var_429, var_274, var_383);
                var_436 = wp::where(var_429, var_286, var_384);
                // hfield_contact_dist[count] = dist                                          <L 499>
                wp::assign_inplace(var_188, var_208, var_421);
                // pos_local = 0.5 * (w1 + w2)                                                <L 502>
                var_438 = wp::add(var_423, var_424);
                var_439 = wp::mul(var_437, var_438);
                // pos = hf_mat @ pos_local + hf_pos                                          <L 503>
                var_440 = wp::mul(var_61, var_439);
                var_441 = wp::add(var_440, var_57);
                // hfield_contact_pos[count, 0] = pos[0]                                      <L 504>
                var_443 = wp::extract(var_441, var_442);
                wp::assign_inplace(var_189, var_208, var_444, var_443);
                // hfield_contact_pos[count, 1] = pos[1]                                      <L 505>
                var_446 = wp::extract(var_441, var_445);
                wp::assign_inplace(var_189, var_208, var_447, var_446);
                // hfield_contact_pos[count, 2] = pos[2]                                      <L 506>
                var_449 = wp::extract(var_441, var_448);
                wp::assign_inplace(var_189, var_208, var_450, var_449);
                // frame_local = make_frame(w1 - w2)                                          <L 508>
                var_451 = wp::sub(var_423, var_424);
                var_452 = make_frame_0(var_451);
                // normal_local = wp.vec3(frame_local[0, 0], frame_local[0, 1], frame_local[0, 2])       <L 509>
                var_455 = wp::extract(var_452, var_453, var_454);
                var_458 = wp::extract(var_452, var_456, var_457);
                var_461 = wp::extract(var_452, var_459, var_460);
                var_462 = wp::vec_t<3, wp::float32>(var_455, var_458, var_461);
                // normal = hf_mat @ normal_local                                             <L 510>
                var_463 = wp::mul(var_61, var_462);
                // hfield_contact_normal[count, 0] = normal[0]                                <L 511>
                var_465 = wp::extract(var_463, var_464);
                wp::assign_inplace(var_190, var_208, var_466, var_465);
                // hfield_contact_normal[count, 1] = normal[1]                                <L 512>
                var_468 = wp::extract(var_463, var_467);
                wp::assign_inplace(var_190, var_208, var_469, var_468);
                // hfield_contact_normal[count, 2] = normal[2]                                <L 513>
                var_471 = wp::extract(var_463, var_470);
                wp::assign_inplace(var_190, var_208, var_472, var_471);
                // if dist < min_dist:                                                        <L 516>
                var_473 = (var_421 < var_192);
                if (var_473) {
                    // min_dist = dist                                                        <L 517>
                    var_474 = wp::copy(var_421);
                    // min_normal = normal                                                    <L 518>
                    var_475 = wp::copy(var_463);
                    // min_pos = pos                                                          <L 519>
                    var_476 = wp::copy(var_441);
                    // min_id = count                                                         <L 520>
                    var_477 = wp::copy(var_208);
                }
                var_478 = wp::where(var_473, var_474, var_192);
                var_479 = wp::where(var_473, var_475, var_193);
                var_480 = wp::where(var_473, var_476, var_194);
                var_481 = wp::where(var_473, var_477, var_196);
                // count += 1                                                                 <L 522>
                var_483 = wp::add(var_208, var_482);
                wp::assign(var_192, var_478);
                wp::assign(var_193, var_479);
                wp::assign(var_194, var_480);
                wp::assign(var_196, var_481);
                wp::assign(var_208, var_483);
                wp::assign(var_267, var_434);
                wp::assign(var_274, var_435);
                wp::assign(var_286, var_436);
                goto start_for_8;
            end_for_8:;
            goto start_for_6;
        end_for_6:;
        goto start_for_4;
    end_for_4:;
    // if noverflow > 0:                                                                      <L 525>
    var_485 = (var_210 > var_484);
    if (var_485) {
        // if wp.static(bool(warn_overflow & OverflowType.HFIELD)):                           <L 526>
        // wp.printf(                                                                         <L 527>
        // "height field collision overflow, number of collisions >= %u - please adjust resolution: \n"       <L 528>
        // MJ_MAXCONPAIR,                                                                     <L 531>
        printf(var_487, var_320);
        // wp.atomic_or(overflow_out, worldid, OverflowType.HFIELD)                           <L 533>
        var_490 = wp::atomic_or(var_overflow_out, var_26, var_489);
    }
    // if count == 0:                                                                         <L 536>
    var_492 = (var_208 == var_491);
    if (var_492) {
        // return                                                                             <L 537>
        return;
    }
    // write_contact(                                                                         <L 540>
    // naconmax_in,                                                                           <L 541>
    // 0,                                                                                     <L 542>
    // min_dist,                                                                              <L 543>
    // min_pos,                                                                               <L 544>
    // make_frame(min_normal),                                                                <L 545>
    var_494 = make_frame_0(var_193);
    // margin,                                                                                <L 546>
    // gap,                                                                                   <L 547>
    // condim,                                                                                <L 548>
    // friction,                                                                              <L 549>
    // solref,                                                                                <L 550>
    // solreffriction,                                                                        <L 551>
    // solimp,                                                                                <L 552>
    // adhesion,                                                                              <L 553>
    // geoms,                                                                                 <L 554>
    // collision_pairid,                                                                      <L 555>
    // worldid,                                                                               <L 556>
    // contact_dist_out,                                                                      <L 557>
    // contact_pos_out,                                                                       <L 558>
    // contact_frame_out,                                                                     <L 559>
    // contact_includemargin_out,                                                             <L 560>
    // contact_friction_out,                                                                  <L 561>
    // contact_solref_out,                                                                    <L 562>
    // contact_solreffriction_out,                                                            <L 563>
    // contact_solimp_out,                                                                    <L 564>
    // contact_dim_out,                                                                       <L 565>
    // contact_geom_out,                                                                      <L 566>
    // contact_efc_address_out,                                                               <L 567>
    // contact_worldid_out,                                                                   <L 568>
    // contact_type_out,                                                                      <L 569>
    // contact_geomcollisionid_out,                                                           <L 570>
    // contact_adhesion_out,                                                                  <L 571>
    // nacon_out,                                                                             <L 572>
    var_495 = write_contact_0(var_naconmax_in, var_493, var_192, var_194, var_494, var_46, var_47, var_48, var_49, var_50, var_51, var_52, var_53, var_7, var_204, var_26, var_contact_dist_out, var_contact_pos_out, var_contact_frame_out, var_contact_includemargin_out, var_contact_friction_out, var_contact_solref_out, var_contact_solreffriction_out, var_contact_solimp_out, var_contact_dim_out, var_contact_geom_out, var_contact_efc_address_out, var_contact_worldid_out, var_contact_type_out, var_contact_geomcollisionid_out, var_contact_adhesion_out, var_nacon_out);
    // if wp.static(True):                                                                    <L 576>
    // MIN_DIST_TO_NEXT_CONTACT = 1.0e-3                                                      <L 577>
    // id1 = int(-1)                                                                          <L 580>
    var_499 = wp::int(var_498);
    // dist1 = float(-MJ_MAXVAL)                                                              <L 581>
    var_501 = wp::float(var_500);
    // for i in range(count):                                                                 <L 582>
    var_502 = wp::range(var_208);
    start_for_11:;
        if (iter_cmp(var_502) == 0) goto end_for_11;
        var_503 = wp::iter_next(var_502);
        // if i == min_id:                                                                    <L 583>
        var_504 = (var_503 == var_196);
        if (var_504) {
            // continue                                                                       <L 584>
            goto start_for_11;
        }
        // hf_pos = wp.vec3(hfield_contact_pos[i, 0], hfield_contact_pos[i, 1], hfield_contact_pos[i, 2])       <L 586>
        var_506 = wp::extract(var_189, var_503, var_505);
        var_508 = wp::extract(var_189, var_503, var_507);
        var_510 = wp::extract(var_189, var_503, var_509);
        var_511 = wp::vec_t<3, wp::float32>(var_506, var_508, var_510);
        // dist = wp.norm_l2(hf_pos - min_pos)                                                <L 587>
        var_512 = wp::sub(var_511, var_194);
        var_513 = norm_l2_0(var_512);
        // if dist > dist1:                                                                   <L 589>
        var_514 = (var_513 > var_501);
        if (var_514) {
            // id1 = i                                                                        <L 590>
            var_515 = wp::copy(var_503);
            // dist1 = dist                                                                   <L 591>
            var_516 = wp::copy(var_513);
        }
        var_517 = wp::where(var_514, var_515, var_499);
        var_518 = wp::where(var_514, var_516, var_501);
        wp::assign(var_57, var_511);
        wp::assign(var_421, var_513);
        wp::assign(var_499, var_517);
        wp::assign(var_501, var_518);
        goto start_for_11;
    end_for_11:;
    // if id1 == -1 or (0.0 < dist1 and dist1 < MIN_DIST_TO_NEXT_CONTACT):                    <L 593>
    var_521 = (var_499 == var_520);
    var_519 = var_521;
    if (!var_519) {
        var_524 = (var_523 < var_501);
        var_522 = var_524;
        if (var_522) {
            var_525 = (var_501 < var_497);
            var_522 = var_522 && var_525;
        }
        var_519 = var_519 || var_522;
    }
    if (var_519) {
        // return                                                                             <L 594>
        return;
    }
    // pos1 = wp.vec3(hfield_contact_pos[id1, 0], hfield_contact_pos[id1, 1], hfield_contact_pos[id1, 2])       <L 596>
    var_527 = wp::extract(var_189, var_499, var_526);
    var_529 = wp::extract(var_189, var_499, var_528);
    var_531 = wp::extract(var_189, var_499, var_530);
    var_532 = wp::vec_t<3, wp::float32>(var_527, var_529, var_531);
    // normal1 = wp.vec3(hfield_contact_normal[id1, 0], hfield_contact_normal[id1, 1], hfield_contact_normal[id1, 2])       <L 597>
    var_534 = wp::extract(var_190, var_499, var_533);
    var_536 = wp::extract(var_190, var_499, var_535);
    var_538 = wp::extract(var_190, var_499, var_537);
    var_539 = wp::vec_t<3, wp::float32>(var_534, var_536, var_538);
    // write_contact(                                                                         <L 599>
    // naconmax_in,                                                                           <L 600>
    // 1,                                                                                     <L 601>
    // hfield_contact_dist[id1],                                                              <L 602>
    var_541 = wp::extract(var_188, var_499);
    // pos1,                                                                                  <L 603>
    // make_frame(normal1),                                                                   <L 604>
    var_542 = make_frame_0(var_539);
    // margin,                                                                                <L 605>
    // gap,                                                                                   <L 606>
    // condim,                                                                                <L 607>
    // friction,                                                                              <L 608>
    // solref,                                                                                <L 609>
    // solreffriction,                                                                        <L 610>
    // solimp,                                                                                <L 611>
    // adhesion,                                                                              <L 612>
    // geoms,                                                                                 <L 613>
    // collision_pairid,                                                                      <L 614>
    // worldid,                                                                               <L 615>
    // contact_dist_out,                                                                      <L 616>
    // contact_pos_out,                                                                       <L 617>
    // contact_frame_out,                                                                     <L 618>
    // contact_includemargin_out,                                                             <L 619>
    // contact_friction_out,                                                                  <L 620>
    // contact_solref_out,                                                                    <L 621>
    // contact_solreffriction_out,                                                            <L 622>
    // contact_solimp_out,                                                                    <L 623>
    // contact_dim_out,                                                                       <L 624>
    // contact_geom_out,                                                                      <L 625>
    // contact_efc_address_out,                                                               <L 626>
    // contact_worldid_out,                                                                   <L 627>
    // contact_type_out,                                                                      <L 628>
    // contact_geomcollisionid_out,                                                           <L 629>
    // contact_adhesion_out,                                                                  <L 630>
    // nacon_out,                                                                             <L 631>
    var_543 = write_contact_0(var_naconmax_in, var_540, var_541, var_532, var_542, var_46, var_47, var_48, var_49, var_50, var_51, var_52, var_53, var_7, var_204, var_26, var_contact_dist_out, var_contact_pos_out, var_contact_frame_out, var_contact_includemargin_out, var_contact_friction_out, var_contact_solref_out, var_contact_solreffriction_out, var_contact_solimp_out, var_contact_dim_out, var_contact_geom_out, var_contact_efc_address_out, var_contact_worldid_out, var_contact_type_out, var_contact_geomcollisionid_out, var_contact_adhesion_out, var_nacon_out);
    // dist_min1 = wp.cross(min_normal, min_pos - pos1)                                       <L 635>
    var_544 = wp::sub(var_194, var_532);
    var_545 = wp::cross(var_193, var_544);
    // id2 = int(-1)                                                                          <L 637>
    var_547 = wp::int(var_546);
    // dist_12 = float(-MJ_MAXVAL)                                                            <L 638>
    var_549 = wp::float(var_548);
    // for i in range(count):                                                                 <L 639>
    var_550 = wp::range(var_208);
    start_for_14:;
        if (iter_cmp(var_550) == 0) goto end_for_14;
        var_551 = wp::iter_next(var_550);
        // if i == min_id or i == id1:                                                        <L 640>
        var_553 = (var_551 == var_196);
        var_552 = var_553;
        if (!var_552) {
            var_554 = (var_551 == var_499);
            var_552 = var_552 || var_554;
        }
        if (var_552) {
            // continue                                                                       <L 641>
            goto start_for_14;
        }
        // hf_pos = wp.vec3(hfield_contact_pos[i, 0], hfield_contact_pos[i, 1], hfield_contact_pos[i, 2])       <L 643>
        var_556 = wp::extract(var_189, var_551, var_555);
        var_558 = wp::extract(var_189, var_551, var_557);
        var_560 = wp::extract(var_189, var_551, var_559);
        var_561 = wp::vec_t<3, wp::float32>(var_556, var_558, var_560);
        // dist = wp.abs(wp.dot(hf_pos - min_pos, dist_min1))                                 <L 644>
        var_562 = wp::sub(var_561, var_194);
        var_563 = wp::dot(var_562, var_545);
        var_564 = wp::abs(var_563);
        // if dist > dist_12:                                                                 <L 646>
        var_565 = (var_564 > var_549);
        if (var_565) {
            // id2 = i                                                                        <L 647>
            var_566 = wp::copy(var_551);
            // dist_12 = dist                                                                 <L 648>
            var_567 = wp::copy(var_564);
        }
        var_568 = wp::where(var_565, var_566, var_547);
        var_569 = wp::where(var_565, var_567, var_549);
        wp::assign(var_57, var_561);
        wp::assign(var_421, var_564);
        wp::assign(var_547, var_568);
        wp::assign(var_549, var_569);
        goto start_for_14;
    end_for_14:;
    // if id2 == -1 or (0.0 < dist_12 and dist_12 < MIN_DIST_TO_NEXT_CONTACT):                <L 650>
    var_572 = (var_547 == var_571);
    var_570 = var_572;
    if (!var_570) {
        var_575 = (var_574 < var_549);
        var_573 = var_575;
        if (var_573) {
            var_576 = (var_549 < var_497);
            var_573 = var_573 && var_576;
        }
        var_570 = var_570 || var_573;
    }
    if (var_570) {
        // return                                                                             <L 651>
        return;
    }
    // pos2 = wp.vec3(hfield_contact_pos[id2, 0], hfield_contact_pos[id2, 1], hfield_contact_pos[id2, 2])       <L 653>
    var_578 = wp::extract(var_189, var_547, var_577);
    var_580 = wp::extract(var_189, var_547, var_579);
    var_582 = wp::extract(var_189, var_547, var_581);
    var_583 = wp::vec_t<3, wp::float32>(var_578, var_580, var_582);
    // normal2 = wp.vec3(hfield_contact_normal[id2, 0], hfield_contact_normal[id2, 1], hfield_contact_normal[id2, 2])       <L 654>
    var_585 = wp::extract(var_190, var_547, var_584);
    var_587 = wp::extract(var_190, var_547, var_586);
    var_589 = wp::extract(var_190, var_547, var_588);
    var_590 = wp::vec_t<3, wp::float32>(var_585, var_587, var_589);
    // write_contact(                                                                         <L 656>
    // naconmax_in,                                                                           <L 657>
    // 2,                                                                                     <L 658>
    // hfield_contact_dist[id2],                                                              <L 659>
    var_592 = wp::extract(var_188, var_547);
    // pos2,                                                                                  <L 660>
    // make_frame(normal2),                                                                   <L 661>
    var_593 = make_frame_0(var_590);
    // margin,                                                                                <L 662>
    // gap,                                                                                   <L 663>
    // condim,                                                                                <L 664>
    // friction,                                                                              <L 665>
    // solref,                                                                                <L 666>
    // solreffriction,                                                                        <L 667>
    // solimp,                                                                                <L 668>
    // adhesion,                                                                              <L 669>
    // geoms,                                                                                 <L 670>
    // collision_pairid,                                                                      <L 671>
    // worldid,                                                                               <L 672>
    // contact_dist_out,                                                                      <L 673>
    // contact_pos_out,                                                                       <L 674>
    // contact_frame_out,                                                                     <L 675>
    // contact_includemargin_out,                                                             <L 676>
    // contact_friction_out,                                                                  <L 677>
    // contact_solref_out,                                                                    <L 678>
    // contact_solreffriction_out,                                                            <L 679>
    // contact_solimp_out,                                                                    <L 680>
    // contact_dim_out,                                                                       <L 681>
    // contact_geom_out,                                                                      <L 682>
    // contact_efc_address_out,                                                               <L 683>
    // contact_worldid_out,                                                                   <L 684>
    // contact_type_out,                                                                      <L 685>
    // contact_geomcollisionid_out,                                                           <L 686>
    // contact_adhesion_out,                                                                  <L 687>
    // nacon_out,                                                                             <L 688>
    var_594 = write_contact_0(var_naconmax_in, var_591, var_592, var_583, var_593, var_46, var_47, var_48, var_49, var_50, var_51, var_52, var_53, var_7, var_204, var_26, var_contact_dist_out, var_contact_pos_out, var_contact_frame_out, var_contact_includemargin_out, var_contact_friction_out, var_contact_solref_out, var_contact_solreffriction_out, var_contact_solimp_out, var_contact_dim_out, var_contact_geom_out, var_contact_efc_address_out, var_contact_worldid_out, var_contact_type_out, var_contact_geomcollisionid_out, var_contact_adhesion_out, var_nacon_out);
    // vec_min2 = wp.cross(min_normal, min_pos - pos2)                                        <L 692>
    var_595 = wp::sub(var_194, var_583);
    var_596 = wp::cross(var_193, var_595);
    // vec_12 = wp.cross(min_normal, pos1 - pos2)                                             <L 693>
    var_597 = wp::sub(var_532, var_583);
    var_598 = wp::cross(var_193, var_597);
    // id3 = int(-1)                                                                          <L 695>
    var_600 = wp::int(var_599);
    // dist3 = float(-MJ_MAXVAL)                                                              <L 696>
    var_602 = wp::float(var_601);
    // for i in range(count):                                                                 <L 697>
    var_603 = wp::range(var_208);
    start_for_17:;
        if (iter_cmp(var_603) == 0) goto end_for_17;
        var_604 = wp::iter_next(var_603);
        // if i == min_id or i == id1 or i == id2:                                            <L 698>
        var_606 = (var_604 == var_196);
        var_605 = var_606;
        if (!var_605) {
            var_607 = (var_604 == var_499);
            var_605 = var_605 || var_607;
        }
        if (!var_605) {
            var_608 = (var_604 == var_547);
            var_605 = var_605 || var_608;
        }
        if (var_605) {
            // continue                                                                       <L 699>
            goto start_for_17;
        }
        // hf_pos = wp.vec3(hfield_contact_pos[i, 0], hfield_contact_pos[i, 1], hfield_contact_pos[i, 2])       <L 701>
        var_610 = wp::extract(var_189, var_604, var_609);
        var_612 = wp::extract(var_189, var_604, var_611);
        var_614 = wp::extract(var_189, var_604, var_613);
        var_615 = wp::vec_t<3, wp::float32>(var_610, var_612, var_614);
        // dist = wp.abs(wp.dot(hf_pos - min_pos, vec_min2)) + wp.abs(wp.dot(pos1 - hf_pos, vec_12))       <L 702>
        var_616 = wp::sub(var_615, var_194);
        var_617 = wp::dot(var_616, var_596);
        var_618 = wp::abs(var_617);
        var_619 = wp::sub(var_532, var_615);
        var_620 = wp::dot(var_619, var_598);
        var_621 = wp::abs(var_620);
        var_622 = wp::add(var_618, var_621);
        // if dist > dist3:                                                                   <L 704>
        var_623 = (var_622 > var_602);
        if (var_623) {
            // id3 = i                                                                        <L 705>
            var_624 = wp::copy(var_604);
            // dist3 = dist                                                                   <L 706>
            var_625 = wp::copy(var_622);
        }
        var_626 = wp::where(var_623, var_624, var_600);
        var_627 = wp::where(var_623, var_625, var_602);
        wp::assign(var_57, var_615);
        wp::assign(var_421, var_622);
        wp::assign(var_600, var_626);
        wp::assign(var_602, var_627);
        goto start_for_17;
    end_for_17:;
    // if id3 == -1 or (0.0 < dist3 and dist3 < MIN_DIST_TO_NEXT_CONTACT):                    <L 708>
    var_630 = (var_600 == var_629);
    var_628 = var_630;
    if (!var_628) {
        var_633 = (var_632 < var_602);
        var_631 = var_633;
        if (var_631) {
            var_634 = (var_602 < var_497);
            var_631 = var_631 && var_634;
        }
        var_628 = var_628 || var_631;
    }
    if (var_628) {
        // return                                                                             <L 709>
        return;
    }
    // pos3 = wp.vec3(hfield_contact_pos[id3, 0], hfield_contact_pos[id3, 1], hfield_contact_pos[id3, 2])       <L 711>
    var_636 = wp::extract(var_189, var_600, var_635);
    var_638 = wp::extract(var_189, var_600, var_637);
    var_640 = wp::extract(var_189, var_600, var_639);
    var_641 = wp::vec_t<3, wp::float32>(var_636, var_638, var_640);
    // normal3 = wp.vec3(hfield_contact_normal[id3, 0], hfield_contact_normal[id3, 1], hfield_contact_normal[id3, 2])       <L 712>
    var_643 = wp::extract(var_190, var_600, var_642);
    var_645 = wp::extract(var_190, var_600, var_644);
    var_647 = wp::extract(var_190, var_600, var_646);
    var_648 = wp::vec_t<3, wp::float32>(var_643, var_645, var_647);
    // write_contact(                                                                         <L 714>
    // naconmax_in,                                                                           <L 715>
    // 3,                                                                                     <L 716>
    // hfield_contact_dist[id3],                                                              <L 717>
    var_650 = wp::extract(var_188, var_600);
    // pos3,                                                                                  <L 718>
    // make_frame(normal3),                                                                   <L 719>
    var_651 = make_frame_0(var_648);
    // margin,                                                                                <L 720>
    // gap,                                                                                   <L 721>
    // condim,                                                                                <L 722>
    // friction,                                                                              <L 723>
    // solref,                                                                                <L 724>
    // solreffriction,                                                                        <L 725>
    // solimp,                                                                                <L 726>
    // adhesion,                                                                              <L 727>
    // geoms,                                                                                 <L 728>
    // collision_pairid,                                                                      <L 729>
    // worldid,                                                                               <L 730>
    // contact_dist_out,                                                                      <L 731>
    // contact_pos_out,                                                                       <L 732>
    // contact_frame_out,                                                                     <L 733>
    // contact_includemargin_out,                                                             <L 734>
    // contact_friction_out,                                                                  <L 735>
    // contact_solref_out,                                                                    <L 736>
    // contact_solreffriction_out,                                                            <L 737>
    // contact_solimp_out,                                                                    <L 738>
    // contact_dim_out,                                                                       <L 739>
    // contact_geom_out,                                                                      <L 740>
    // contact_efc_address_out,                                                               <L 741>
    // contact_worldid_out,                                                                   <L 742>
    // contact_type_out,                                                                      <L 743>
    // contact_geomcollisionid_out,                                                           <L 744>
    // contact_adhesion_out,                                                                  <L 745>
    // nacon_out,                                                                             <L 746>
    var_652 = write_contact_0(var_naconmax_in, var_649, var_650, var_641, var_651, var_46, var_47, var_48, var_49, var_50, var_51, var_52, var_53, var_7, var_204, var_26, var_contact_dist_out, var_contact_pos_out, var_contact_frame_out, var_contact_includemargin_out, var_contact_friction_out, var_contact_solref_out, var_contact_solreffriction_out, var_contact_solimp_out, var_contact_dim_out, var_contact_geom_out, var_contact_efc_address_out, var_contact_worldid_out, var_contact_type_out, var_contact_geomcollisionid_out, var_contact_adhesion_out, var_nacon_out);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379 *_wp_args)
{
    ccd_hfield_kernel_builder__locals__ccd_hfield_kernel_4b517379_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


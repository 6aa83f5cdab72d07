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

struct wp_args__primitive_narrowphase__locals__primitive_narrowphase_d322e2a1 {
    wp::array_t<wp::int32> geom_type;
    wp::array_t<wp::int32> geom_condim;
    wp::array_t<wp::int32> geom_dataid;
    wp::array_t<wp::int32> geom_priority;
    wp::array_t<wp::float32> geom_solmix;
    wp::array_t<wp::vec_t<2, wp::float32>> geom_solref;
    wp::array_t<wp::vec_t<5, wp::float32>> geom_solimp;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_size;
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
    wp::array_t<wp::int32> ncollision_in;
    wp::array_t<wp::vec_t<2, wp::int32>> collision_pair_in;
    wp::array_t<wp::vec_t<2, wp::int32>> collision_pairid_in;
    wp::array_t<wp::int32> collision_worldid_in;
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
};


template <bool wp_linear_contiguous>
static void _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__primitive_narrowphase__locals__primitive_narrowphase_d322e2a1 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_geom_type = _wp_args->geom_type;
    wp::array_t<wp::int32> var_geom_condim = _wp_args->geom_condim;
    wp::array_t<wp::int32> var_geom_dataid = _wp_args->geom_dataid;
    wp::array_t<wp::int32> var_geom_priority = _wp_args->geom_priority;
    wp::array_t<wp::float32> var_geom_solmix = _wp_args->geom_solmix;
    wp::array_t<wp::vec_t<2, wp::float32>> var_geom_solref = _wp_args->geom_solref;
    wp::array_t<wp::vec_t<5, wp::float32>> var_geom_solimp = _wp_args->geom_solimp;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size = _wp_args->geom_size;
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
    wp::array_t<wp::int32> var_ncollision_in = _wp_args->ncollision_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pair_in = _wp_args->collision_pair_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_collision_pairid_in = _wp_args->collision_pairid_in;
    wp::array_t<wp::int32> var_collision_worldid_in = _wp_args->collision_worldid_in;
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
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::vec_t<2, wp::int32> var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::int32 var_17;
    wp::vec_t<5, wp::float32> var_18;
    wp::vec_t<2, wp::float32> var_19;
    wp::vec_t<2, wp::float32> var_20;
    wp::vec_t<5, wp::float32> var_21;
    wp::float32 var_22;
    Geom_4022bfa7 var_23;
    Geom_4022bfa7 var_24;
    //---------
    // forward
    // def primitive_narrowphase(                                                             <L 1290>
    // tid = wp.tid()                                                                         <L 1353>
    var_0 = builtin_tid1d();
    // if tid >= ncollision_in[0]:                                                            <L 1355>
    var_2 = wp::address(var_ncollision_in, var_1);
    var_5 = wp::load(var_2, var_ncollision_in, var_4);
    var_3 = (var_0 >= var_5);
    if (var_3) {
        // return                                                                             <L 1356>
        return;
    }
    // geoms = collision_pair_in[tid]                                                         <L 1358>
    var_6 = wp::address(var_collision_pair_in, var_0);
    var_9 = wp::load(var_6, var_collision_pair_in, var_8);
    var_7 = wp::copy(var_9);
    // worldid = collision_worldid_in[tid]                                                    <L 1359>
    var_10 = wp::address(var_collision_worldid_in, var_0);
    var_13 = wp::load(var_10, var_collision_worldid_in, var_12);
    var_11 = wp::copy(var_13);
    // _, margin, gap, condim, friction, solref, solreffriction, solimp, adhesion = contact_params(       <L 1361>
    // geom_condim,                                                                           <L 1362>
    // geom_priority,                                                                         <L 1363>
    // geom_solmix,                                                                           <L 1364>
    // geom_solref,                                                                           <L 1365>
    // geom_solimp,                                                                           <L 1366>
    // geom_friction,                                                                         <L 1367>
    // geom_margin,                                                                           <L 1368>
    // geom_gap,                                                                              <L 1369>
    // geom_adhesion,                                                                         <L 1370>
    // pair_dim,                                                                              <L 1371>
    // pair_solref,                                                                           <L 1372>
    // pair_solreffriction,                                                                   <L 1373>
    // pair_solimp,                                                                           <L 1374>
    // pair_margin,                                                                           <L 1375>
    // pair_gap,                                                                              <L 1376>
    // pair_adhesion,                                                                         <L 1377>
    // pair_friction,                                                                         <L 1378>
    // collision_pair_in,                                                                     <L 1379>
    // collision_pairid_in,                                                                   <L 1380>
    // tid,                                                                                   <L 1381>
    // worldid,                                                                               <L 1382>
    contact_params_0(var_geom_condim, var_geom_priority, var_geom_solmix, var_geom_solref, var_geom_solimp, var_geom_friction, var_geom_margin, var_geom_gap, var_geom_adhesion, var_pair_dim, var_pair_solref, var_pair_solreffriction, var_pair_solimp, var_pair_margin, var_pair_gap, var_pair_adhesion, var_pair_friction, var_collision_pair_in, var_collision_pairid_in, var_0, var_11, var_14, var_15, var_16, var_17, var_18, var_19, var_20, var_21, var_22);
    // geom1, geom2 = geom_collision_pair(                                                    <L 1385>
    // geom_type,                                                                             <L 1386>
    // geom_dataid,                                                                           <L 1387>
    // geom_size,                                                                             <L 1388>
    // mesh_vertadr,                                                                          <L 1389>
    // mesh_vertnum,                                                                          <L 1390>
    // mesh_graphadr,                                                                         <L 1391>
    // mesh_vert,                                                                             <L 1392>
    // mesh_graph,                                                                            <L 1393>
    // mesh_polynum,                                                                          <L 1394>
    // mesh_polyadr,                                                                          <L 1395>
    // mesh_polynormal,                                                                       <L 1396>
    // mesh_polyvertadr,                                                                      <L 1397>
    // mesh_polyvertnum,                                                                      <L 1398>
    // mesh_polyvert,                                                                         <L 1399>
    // mesh_polymapadr,                                                                       <L 1400>
    // mesh_polymapnum,                                                                       <L 1401>
    // mesh_polymap,                                                                          <L 1402>
    // geom_xpos_in,                                                                          <L 1403>
    // geom_xmat_in,                                                                          <L 1404>
    // geoms,                                                                                 <L 1405>
    // worldid,                                                                               <L 1406>
    geom_collision_pair_0(var_geom_type, var_geom_dataid, var_geom_size, var_mesh_vertadr, var_mesh_vertnum, var_mesh_graphadr, var_mesh_vert, var_mesh_graph, var_mesh_polynum, var_mesh_polyadr, var_mesh_polynormal, var_mesh_polyvertadr, var_mesh_polyvertnum, var_mesh_polyvert, var_mesh_polymapadr, var_mesh_polymapnum, var_mesh_polymap, var_geom_xpos_in, var_geom_xmat_in, var_7, var_11, var_23, var_24);
    // for i in range(wp.static(len(primitive_collisions_func))):                             <L 1409>
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__primitive_narrowphase__locals__primitive_narrowphase_d322e2a1 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__primitive_narrowphase__locals__primitive_narrowphase_d322e2a1 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__primitive_narrowphase__locals__primitive_narrowphase_d322e2a1 *_wp_args)
{
    _primitive_narrowphase__locals__primitive_narrowphase_d322e2a1_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1188
static wp::vec_t<3, wp::float32> _compute_jacp_0(
    wp::vec_t<6, wp::float32> var_cdof_clip,
    wp::vec_t<3, wp::float32> var_offset,
    wp::int32 var_affect)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = 0.0;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<3, wp::float32> var_6;
    wp::vec_t<3, wp::float32> var_7;
    //---------
    // forward
    // def _compute_jacp(cdof_clip: wp.spatial_vector, offset: wp.vec3, affect: int) -> wp.vec3:       <L 1189>
    // if affect == 0:                                                                        <L 1190>
    var_1 = (var_affect == var_0);
    if (var_1) {
        // return wp.vec3(0.0)                                                                <L 1191>
        var_3 = wp::vec_t<3, wp::float32>(var_2);
        return var_3;
    }
    // cdof_lin = wp.spatial_bottom(cdof_clip)                                                <L 1192>
    var_4 = wp::spatial_bottom(var_cdof_clip);
    // cdof_ang = wp.spatial_top(cdof_clip)                                                   <L 1193>
    var_5 = wp::spatial_top(var_cdof_clip);
    // return cdof_lin + wp.cross(cdof_ang, offset)                                           <L 1194>
    var_6 = wp::cross(var_5, var_offset);
    var_7 = wp::add(var_4, var_6);
    return var_7;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1197
static wp::vec_t<3, wp::float32> _compute_jacr_0(
    wp::vec_t<6, wp::float32> var_cdof_clip,
    wp::int32 var_affect)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = 0.0;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    //---------
    // forward
    // def _compute_jacr(cdof_clip: wp.spatial_vector, affect: int) -> wp.vec3:               <L 1198>
    // if affect == 0:                                                                        <L 1199>
    var_1 = (var_affect == var_0);
    if (var_1) {
        // return wp.vec3(0.0)                                                                <L 1200>
        var_3 = wp::vec_t<3, wp::float32>(var_2);
        return var_3;
    }
    // return wp.spatial_top(cdof_clip)                                                       <L 1201>
    var_4 = wp::spatial_top(var_cdof_clip);
    return var_4;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1188
static void adj__compute_jacp_0(
    wp::vec_t<6, wp::float32> var_cdof_clip,
    wp::vec_t<3, wp::float32> var_offset,
    wp::int32 var_affect,
    wp::vec_t<6, wp::float32> & adj_cdof_clip,
    wp::vec_t<3, wp::float32> & adj_offset,
    wp::int32 & adj_affect,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1197
static void adj__compute_jacr_0(
    wp::vec_t<6, wp::float32> var_cdof_clip,
    wp::int32 var_affect,
    wp::vec_t<6, wp::float32> & adj_cdof_clip,
    wp::int32 & adj_affect,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__efc_contact_jac_dense__locals__kernel_1c922000 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> geom_bodyid;
    wp::array_t<wp::int32> body_isdofancestor;
    wp::array_t<wp::int32> ne_in;
    wp::array_t<wp::int32> nf_in;
    wp::array_t<wp::int32> nl_in;
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::float32> qvel_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::int32> contact_efc_address_in;
    wp::array_t<wp::int32> efc_id_in;
    wp::int32 njmax_in;
    wp::int32 nv_padded;
    wp::array_t<wp::int32> condim_in;
    wp::array_t<wp::vec_t<2, wp::int32>> geom_in;
    wp::array_t<wp::vec_t<3, wp::float32>> pos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> frame_in;
    wp::array_t<wp::float32> friction_in;
    wp::array_t<wp::float32> efc_J_out;
    wp::array_t<wp::float32> efc_Jqvel_out;
};


template <bool wp_linear_contiguous>
static void _efc_contact_jac_dense__locals__kernel_1c922000_cpu_kernel_forward(
    wp::launch_bounds_t<3> dim,
    size_t task_index,
    wp_args__efc_contact_jac_dense__locals__kernel_1c922000 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_geom_bodyid = _wp_args->geom_bodyid;
    wp::array_t<wp::int32> var_body_isdofancestor = _wp_args->body_isdofancestor;
    wp::array_t<wp::int32> var_ne_in = _wp_args->ne_in;
    wp::array_t<wp::int32> var_nf_in = _wp_args->nf_in;
    wp::array_t<wp::int32> var_nl_in = _wp_args->nl_in;
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::float32> var_qvel_in = _wp_args->qvel_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::int32> var_contact_efc_address_in = _wp_args->contact_efc_address_in;
    wp::array_t<wp::int32> var_efc_id_in = _wp_args->efc_id_in;
    wp::int32 var_njmax_in = _wp_args->njmax_in;
    wp::int32 var_nv_padded = _wp_args->nv_padded;
    wp::array_t<wp::int32> var_condim_in = _wp_args->condim_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_geom_in = _wp_args->geom_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_pos_in = _wp_args->pos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_frame_in = _wp_args->frame_in;
    wp::array_t<wp::float32> var_friction_in = _wp_args->friction_in;
    wp::array_t<wp::float32> var_efc_J_out = _wp_args->efc_J_out;
    wp::array_t<wp::float32> var_efc_Jqvel_out = _wp_args->efc_Jqvel_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    const wp::int32 var_3 = 32;
    wp::int32 var_4;
    bool var_5;
    wp::array_t<wp::vec_t<6, wp::float32>> var_6;
    const wp::int32 var_7 = 32;
    const bool var_8 = true;
    wp::tile_register_t<wp::vec_t<6, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_9 = wp::tile_register_t<wp::vec_t<6, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::array_t<wp::float32> var_10;
    const bool var_11 = true;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_12 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::int32* var_13;
    wp::int32* var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::int32* var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::int32* var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    wp::int32 var_27;
    const wp::int32 var_28 = -1;
    wp::int32 var_29;
    const wp::int32 var_30 = 0;
    wp::int32 var_31;
    wp::range_t var_32;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 2;
    wp::int32 var_37;
    bool var_38;
    wp::int32 var_39;
    wp::int32* var_40;
    wp::int32 var_41;
    const wp::int32 var_42 = 1;
    wp::int32 var_43;
    const wp::int32 var_44 = 0;
    wp::int32* var_45;
    wp::int32 var_46;
    const wp::int32 var_47 = 2;
    wp::int32 var_48;
    wp::vec_t<2, wp::int32>* var_49;
    wp::vec_t<2, wp::int32> var_50;
    const wp::int32 var_51 = 1;
    wp::vec_t<2, wp::int32> var_52;
    const wp::int32 var_53 = 0;
    wp::int32 var_54;
    wp::int32* var_55;
    wp::int32 var_56;
    const wp::int32 var_57 = 1;
    wp::int32 var_58;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::int32* var_61;
    wp::int32 var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::vec_t<3, wp::float32>* var_65;
    wp::vec_t<3, wp::float32> var_66;
    const wp::int32 var_67 = 1;
    wp::vec_t<3, wp::float32> var_68;
    wp::int32* var_69;
    const wp::int32 var_70 = 1;
    wp::int32 var_71;
    wp::vec_t<3, wp::float32>* var_72;
    wp::vec_t<3, wp::float32> var_73;
    const wp::int32 var_74 = 2;
    wp::vec_t<3, wp::float32> var_75;
    wp::array_t<wp::int32> var_76;
    const bool var_77 = true;
    wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_78 = wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_79 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_80 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::int32* var_81;
    const wp::int32 var_82 = 1;
    wp::int32 var_83;
    wp::vec_t<3, wp::float32>* var_84;
    wp::vec_t<3, wp::float32> var_85;
    const wp::int32 var_86 = 2;
    wp::vec_t<3, wp::float32> var_87;
    wp::array_t<wp::int32> var_88;
    const bool var_89 = true;
    wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_90 = wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_91 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_92 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_93 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_94 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const bool var_95 = false;
    bool var_96;
    const wp::int32 var_97 = 0;
    wp::vec_t<3, wp::float32>* var_98;
    wp::vec_t<3, wp::float32> var_99;
    const wp::int32 var_100 = 2;
    wp::vec_t<3, wp::float32> var_101;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_102 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_103 = 1;
    bool var_104;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_105 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_106 = 1;
    wp::vec_t<3, wp::float32>* var_107;
    wp::vec_t<3, wp::float32> var_108;
    const wp::int32 var_109 = 2;
    wp::vec_t<3, wp::float32> var_110;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_111 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_112 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_113 = 2;
    wp::vec_t<3, wp::float32>* var_114;
    wp::vec_t<3, wp::float32> var_115;
    const wp::int32 var_116 = 2;
    wp::vec_t<3, wp::float32> var_117;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_118 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_119 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::int32 var_120;
    wp::int32 var_121;
    const bool var_122 = false;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_123 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_124 = 1;
    bool var_125;
    wp::int32 var_126;
    const wp::int32 var_127 = 2;
    wp::int32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    const wp::int32 var_131 = 1;
    wp::int32 var_132;
    wp::float32* var_133;
    wp::float32 var_134;
    const wp::int32 var_135 = 2;
    wp::float32 var_136;
    const wp::float32 var_137 = 1.0;
    const wp::float32 var_138 = 2.0;
    const wp::int32 var_139 = 1;
    wp::int32 var_140;
    wp::float32 var_141;
    wp::float32 var_142;
    wp::float32 var_143;
    wp::float32 var_144;
    const wp::int32 var_145 = 1;
    bool var_146;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_147 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_148 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_149 = 2;
    bool var_150;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_151 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_152 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_153 = 3;
    bool var_154;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_155 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_156 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    const wp::int32 var_157 = 4;
    bool var_158;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_159 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_160 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_161 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_162 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_163 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_164 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_165 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_166 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_167 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::array_t<wp::float32> var_168;
    const bool var_169 = true;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>> var_170 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<32>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<1>>> var_171 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<1>>>{};
    const bool var_172 = false;
    wp::array_t<wp::float32> var_173;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<1>>> var_174 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<1>>>{};
    //---------
    // forward
    // def kernel(                                                                            <L 3923>
    // worldid, dof_block_id, tid = wp.tid()                                                  <L 3950>
    builtin_tid3d(var_0, var_1, var_2);
    // dof_start = dof_block_id * wp.static(TILE_SIZE)                                        <L 3952>
    var_4 = wp::mul(var_1, var_3);
    // if dof_start >= nv_padded:                                                             <L 3953>
    var_5 = (var_4 >= var_nv_padded);
    if (var_5) {
        // return                                                                             <L 3954>
        return;
    }
    // cdof_tile = wp.tile_load(cdof_in[worldid], shape=TILE_SIZE, offset=dof_start, bounds_check=True)       <L 3956>
    var_6 = wp::view(var_cdof_in, var_0);
    var_9 = wp::tile_load<wp::vec_t<6, wp::float32>, true, false, 32>(var_6, var_4);
    // qvel_tile = wp.tile_load(qvel_in[worldid], shape=TILE_SIZE, offset=dof_start, bounds_check=True)       <L 3957>
    var_10 = wp::view(var_qvel_in, var_0);
    var_12 = wp::tile_load<wp::float32, true, false, 32>(var_10, var_4);
    // efcid_start = ne_in[worldid] + nf_in[worldid] + nl_in[worldid]                         <L 3959>
    var_13 = wp::address(var_ne_in, var_0);
    var_14 = wp::address(var_nf_in, var_0);
    var_17 = wp::load(var_13, var_ne_in, var_16);
    var_19 = wp::load(var_14, var_nf_in, var_18);
    var_15 = wp::add(var_17, var_19);
    var_20 = wp::address(var_nl_in, var_0);
    var_23 = wp::load(var_20, var_nl_in, var_22);
    var_21 = wp::add(var_15, var_23);
    // efcid_end = wp.min(nefc_in[worldid], njmax_in)                                         <L 3960>
    var_24 = wp::address(var_nefc_in, var_0);
    var_27 = wp::load(var_24, var_nefc_in, var_26);
    var_25 = wp::min(var_27, var_njmax_in);
    // prev_conid = int(-1)                                                                   <L 3962>
    var_29 = wp::int(var_28);
    // condim = int(0)                                                                        <L 3963>
    var_31 = wp::int(var_30);
    // for efcid in range(efcid_start, efcid_end):                                            <L 3965>
    var_32 = wp::range(var_21, var_25);
    start_for_1:;
        if (iter_cmp(var_32) == 0) goto end_for_1;
        var_33 = wp::iter_next(var_32);
        // conid = efc_id_in[worldid, efcid]                                                  <L 3966>
        var_34 = wp::address(var_efc_id_in, var_0, var_33);
        var_37 = wp::load(var_34, var_efc_id_in, var_36);
        var_35 = wp::copy(var_37);
        // if conid != prev_conid:                                                            <L 3969>
        var_38 = (var_35 != var_29);
        if (var_38) {
            // prev_conid = conid                                                             <L 3970>
            var_39 = wp::copy(var_35);
            // condim = condim_in[conid]                                                      <L 3971>
            var_40 = wp::address(var_condim_in, var_35);
            var_43 = wp::load(var_40, var_condim_in, var_42);
            var_41 = wp::copy(var_43);
            // first_efcid = contact_efc_address_in[conid, 0]                                 <L 3972>
            var_45 = wp::address(var_contact_efc_address_in, var_35, var_44);
            var_48 = wp::load(var_45, var_contact_efc_address_in, var_47);
            var_46 = wp::copy(var_48);
            // geom = geom_in[conid]                                                          <L 3974>
            var_49 = wp::address(var_geom_in, var_35);
            var_52 = wp::load(var_49, var_geom_in, var_51);
            var_50 = wp::copy(var_52);
            // body1 = geom_bodyid[geom[0]]                                                   <L 3975>
            var_54 = wp::extract(var_50, var_53);
            var_55 = wp::address(var_geom_bodyid, var_54);
            var_58 = wp::load(var_55, var_geom_bodyid, var_57);
            var_56 = wp::copy(var_58);
            // body2 = geom_bodyid[geom[1]]                                                   <L 3976>
            var_60 = wp::extract(var_50, var_59);
            var_61 = wp::address(var_geom_bodyid, var_60);
            var_64 = wp::load(var_61, var_geom_bodyid, var_63);
            var_62 = wp::copy(var_64);
            // con_pos = pos_in[conid]                                                        <L 3978>
            var_65 = wp::address(var_pos_in, var_35);
            var_68 = wp::load(var_65, var_pos_in, var_67);
            var_66 = wp::copy(var_68);
            // offset1 = con_pos - subtree_com_in[worldid, body_rootid[body1]]                <L 3979>
            var_69 = wp::address(var_body_rootid, var_56);
            var_71 = wp::load(var_69, var_body_rootid, var_70);
            var_72 = wp::address(var_subtree_com_in, var_0, var_71);
            var_75 = wp::load(var_72, var_subtree_com_in, var_74);
            var_73 = wp::sub(var_66, var_75);
            // affects1_tile = wp.tile_load(body_isdofancestor[body1], shape=TILE_SIZE, offset=dof_start, bounds_check=True)       <L 3980>
            var_76 = wp::view(var_body_isdofancestor, var_56);
            var_78 = wp::tile_load<wp::int32, true, false, 32>(var_76, var_4);
            // jacp1_tile = wp.tile_map(support._compute_jacp, cdof_tile, offset1, affects1_tile)       <L 3981>
            var_79 = wp::tile_map(_compute_jacp_0, var_9, var_73, var_78);
            // jacr1_tile = wp.tile_map(support._compute_jacr, cdof_tile, affects1_tile)       <L 3982>
            var_80 = wp::tile_binary_map(_compute_jacr_0, var_9, var_78);
            // offset2 = con_pos - subtree_com_in[worldid, body_rootid[body2]]                <L 3984>
            var_81 = wp::address(var_body_rootid, var_62);
            var_83 = wp::load(var_81, var_body_rootid, var_82);
            var_84 = wp::address(var_subtree_com_in, var_0, var_83);
            var_87 = wp::load(var_84, var_subtree_com_in, var_86);
            var_85 = wp::sub(var_66, var_87);
            // affects2_tile = wp.tile_load(body_isdofancestor[body2], shape=TILE_SIZE, offset=dof_start, bounds_check=True)       <L 3985>
            var_88 = wp::view(var_body_isdofancestor, var_62);
            var_90 = wp::tile_load<wp::int32, true, false, 32>(var_88, var_4);
            // jacp2_tile = wp.tile_map(support._compute_jacp, cdof_tile, offset2, affects2_tile)       <L 3986>
            var_91 = wp::tile_map(_compute_jacp_0, var_9, var_85, var_90);
            // jacr2_tile = wp.tile_map(support._compute_jacr, cdof_tile, affects2_tile)       <L 3987>
            var_92 = wp::tile_binary_map(_compute_jacr_0, var_9, var_90);
            // jacp_dif_tile = wp.tile_map(wp.sub, jacp2_tile, jacp1_tile)                    <L 3989>
            var_93 = wp::tile_binary_map(wp::sub, var_91, var_79);
            // jacr_dif_tile = wp.tile_map(wp.sub, jacr2_tile, jacr1_tile)                    <L 3990>
            var_94 = wp::tile_binary_map(wp::sub, var_92, var_80);
            // if not wp.static(IS_ELLIPTIC):                                                 <L 3992>
            var_96 = wp::unot(var_95);
            if (var_96) {
                // frame_0 = frame_in[conid, 0]                                               <L 3993>
                var_98 = wp::address(var_frame_in, var_35, var_97);
                var_101 = wp::load(var_98, var_frame_in, var_100);
                var_99 = wp::copy(var_101);
                // Ji_0p_tile = wp.tile_map(wp.dot, jacp_dif_tile, frame_0)                   <L 3994>
                var_102 = wp::tile_binary_map(wp::dot, var_93, var_99);
                // if condim > 1:                                                             <L 3996>
                var_104 = (var_41 > var_103);
                if (var_104) {
                    // Ji_0r_tile = wp.tile_map(wp.dot, jacr_dif_tile, frame_0)               <L 3997>
                    var_105 = wp::tile_binary_map(wp::dot, var_94, var_99);
                    // frame_1 = frame_in[conid, 1]                                           <L 3998>
                    var_107 = wp::address(var_frame_in, var_35, var_106);
                    var_110 = wp::load(var_107, var_frame_in, var_109);
                    var_108 = wp::copy(var_110);
                    // Ji_1p_tile = wp.tile_map(wp.dot, jacp_dif_tile, frame_1)               <L 3999>
                    var_111 = wp::tile_binary_map(wp::dot, var_93, var_108);
                    // Ji_1r_tile = wp.tile_map(wp.dot, jacr_dif_tile, frame_1)               <L 4000>
                    var_112 = wp::tile_binary_map(wp::dot, var_94, var_108);
                    // frame_2 = frame_in[conid, 2]                                           <L 4001>
                    var_114 = wp::address(var_frame_in, var_35, var_113);
                    var_117 = wp::load(var_114, var_frame_in, var_116);
                    var_115 = wp::copy(var_117);
                    // Ji_2p_tile = wp.tile_map(wp.dot, jacp_dif_tile, frame_2)               <L 4002>
                    var_118 = wp::tile_binary_map(wp::dot, var_93, var_115);
                    // Ji_2r_tile = wp.tile_map(wp.dot, jacr_dif_tile, frame_2)               <L 4003>
                    var_119 = wp::tile_binary_map(wp::dot, var_94, var_115);
                }
            }
        }
        var_120 = wp::where(var_38, var_39, var_29);
        var_121 = wp::where(var_38, var_41, var_31);
        // if wp.static(IS_ELLIPTIC):                                                         <L 4005>
        // J_tile = Ji_0p_tile                                                                <L 4019>
        var_123 = wp::copy(var_102);
        // if condim > 1:                                                                     <L 4020>
        var_125 = (var_121 > var_124);
        if (var_125) {
            // dimid = efcid - first_efcid                                                    <L 4021>
            var_126 = wp::sub(var_33, var_46);
            // dimid2 = dimid / 2 + 1                                                         <L 4022>
            var_128 = wp::div(var_126, var_127);
            var_130 = wp::add(var_128, var_129);
            // frii = friction_in[conid, dimid2 - 1]                                          <L 4023>
            var_132 = wp::sub(var_130, var_131);
            var_133 = wp::address(var_friction_in, var_35, var_132);
            var_136 = wp::load(var_133, var_friction_in, var_135);
            var_134 = wp::copy(var_136);
            // frii_sign = frii * (1.0 - 2.0 * float(dimid & 1))                              <L 4024>
            var_140 = wp::bit_and(var_126, var_139);
            var_141 = wp::float(var_140);
            var_142 = wp::mul(var_138, var_141);
            var_143 = wp::sub(var_137, var_142);
            var_144 = wp::mul(var_134, var_143);
            // if dimid2 == 1:                                                                <L 4026>
            var_146 = (var_130 == var_145);
            if (var_146) {
                // J_tile = wp.tile_map(wp.add, J_tile, wp.tile_map(wp.mul, Ji_1p_tile, frii_sign))       <L 4027>
                var_147 = wp::tile_binary_map(wp::mul, var_111, var_144);
                var_148 = wp::tile_binary_map(wp::add, var_123, var_147);
            }
            else {
                // elif dimid2 == 2:                                                          <L 4028>
                var_150 = (var_130 == var_149);
                if (var_150) {
                    // J_tile = wp.tile_map(wp.add, J_tile, wp.tile_map(wp.mul, Ji_2p_tile, frii_sign))       <L 4029>
                    var_151 = wp::tile_binary_map(wp::mul, var_118, var_144);
                    var_152 = wp::tile_binary_map(wp::add, var_123, var_151);
                }
                else {
                    // elif dimid2 == 3:                                                      <L 4030>
                    var_154 = (var_130 == var_153);
                    if (var_154) {
                        // J_tile = wp.tile_map(wp.add, J_tile, wp.tile_map(wp.mul, Ji_0r_tile, frii_sign))       <L 4031>
                        var_155 = wp::tile_binary_map(wp::mul, var_105, var_144);
                        var_156 = wp::tile_binary_map(wp::add, var_123, var_155);
                    }
                    else {
                        // elif dimid2 == 4:                                                  <L 4032>
                        var_158 = (var_130 == var_157);
                        if (var_158) {
                            // J_tile = wp.tile_map(wp.add, J_tile, wp.tile_map(wp.mul, Ji_1r_tile, frii_sign))       <L 4033>
                            var_159 = wp::tile_binary_map(wp::mul, var_112, var_144);
                            var_160 = wp::tile_binary_map(wp::add, var_123, var_159);
                        }
                        else {
                            // J_tile = wp.tile_map(wp.add, J_tile, wp.tile_map(wp.mul, Ji_2r_tile, frii_sign))       <L 4035>
                            var_161 = wp::tile_binary_map(wp::mul, var_119, var_144);
                            var_162 = wp::tile_binary_map(wp::add, var_123, var_161);
                        }
                        var_163 = wp::where(var_158, var_160, var_162);
                    }
                    var_164 = wp::where(var_154, var_156, var_163);
                }
                var_165 = wp::where(var_150, var_152, var_164);
            }
            var_166 = wp::where(var_146, var_148, var_165);
        }
        var_167 = wp::where(var_125, var_166, var_123);
        // wp.tile_store(efc_J_out[worldid, efcid], J_tile, offset=dof_start, bounds_check=True)       <L 4037>
        var_168 = wp::view(var_efc_J_out, var_0, var_33);
        wp::tile_store<wp::float32, true, false>(var_168, var_4, var_167);
        // Jqvel_tile = wp.tile_map(wp.mul, J_tile, qvel_tile)                                <L 4039>
        var_170 = wp::tile_binary_map(wp::mul, var_167, var_12);
        // Jqvel_sum = wp.tile_reduce(wp.add, Jqvel_tile)                                     <L 4040>
        var_171 = wp::tile_reduce(wp::add, var_170);
        // if wp.static(deterministic):                                                       <L 4042>
        // wp.tile_atomic_add(efc_Jqvel_out[worldid], Jqvel_sum, offset=efcid)                <L 4046>
        var_173 = wp::view(var_efc_Jqvel_out, var_0);
        var_174 = wp::tile_atomic_add<wp::float32, true>(var_173, var_33, var_171);
        wp::assign(var_29, var_120);
        wp::assign(var_31, var_121);
        goto start_for_1;
    end_for_1:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _efc_contact_jac_dense__locals__kernel_1c922000_cpu_forward_tasks(
    wp::launch_bounds_t<3> *dim,
    wp_args__efc_contact_jac_dense__locals__kernel_1c922000 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _efc_contact_jac_dense__locals__kernel_1c922000_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _efc_contact_jac_dense__locals__kernel_1c922000_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _efc_contact_jac_dense__locals__kernel_1c922000_cpu_forward_dispatch(
    wp::launch_bounds_t<3> *dim,
    wp_args__efc_contact_jac_dense__locals__kernel_1c922000 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _efc_contact_jac_dense__locals__kernel_1c922000_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _efc_contact_jac_dense__locals__kernel_1c922000_cpu_forward(
    wp::launch_bounds_t<3> *dim,
    wp_args__efc_contact_jac_dense__locals__kernel_1c922000 *_wp_args)
{
    _efc_contact_jac_dense__locals__kernel_1c922000_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


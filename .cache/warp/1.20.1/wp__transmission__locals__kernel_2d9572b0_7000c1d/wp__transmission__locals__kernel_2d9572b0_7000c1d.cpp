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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:115
static wp::quat_t<wp::float32> quat_inv_0(
    wp::quat_t<wp::float32> var_quat)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 2;
    wp::float32 var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 3;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::quat_t<wp::float32> var_11;
    //---------
    // forward
    // def quat_inv(quat: wp.quat) -> wp.quat:                                                <L 116>
    // return wp.quat(quat[0], -quat[1], -quat[2], -quat[3])                                  <L 117>
    var_1 = wp::extract(var_quat, var_0);
    var_3 = wp::extract(var_quat, var_2);
    var_4 = wp::neg(var_3);
    var_6 = wp::extract(var_quat, var_5);
    var_7 = wp::neg(var_6);
    var_9 = wp::extract(var_quat, var_8);
    var_10 = wp::neg(var_9);
    var_11 = wp::quat_t<wp::float32>(var_1, var_4, var_7, var_10);
    return var_11;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:44
static wp::vec_t<3, wp::float32> rot_vec_quat_0(
    wp::vec_t<3, wp::float32> var_vec,
    wp::quat_t<wp::float32> var_quat)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 2;
    wp::float32 var_5;
    const wp::int32 var_6 = 3;
    wp::float32 var_7;
    wp::vec_t<3, wp::float32> var_8;
    const wp::float32 var_9 = 2.0;
    wp::float32 var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::vec_t<3, wp::float32> var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::vec_t<3, wp::float32> var_17;
    const wp::float32 var_18 = 2.0;
    wp::float32 var_19;
    wp::vec_t<3, wp::float32> var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::vec_t<3, wp::float32> var_22;
    //---------
    // forward
    // def rot_vec_quat(vec: wp.vec3, quat: wp.quat) -> wp.vec3:                              <L 45>
    // s, u = quat[0], wp.vec3(quat[1], quat[2], quat[3])                                     <L 46>
    var_1 = wp::extract(var_quat, var_0);
    var_3 = wp::extract(var_quat, var_2);
    var_5 = wp::extract(var_quat, var_4);
    var_7 = wp::extract(var_quat, var_6);
    var_8 = wp::vec_t<3, wp::float32>(var_3, var_5, var_7);
    // r = 2.0 * (wp.dot(u, vec) * u) + (s * s - wp.dot(u, u)) * vec                          <L 47>
    var_10 = wp::dot(var_8, var_vec);
    var_11 = wp::mul(var_10, var_8);
    var_12 = wp::mul(var_9, var_11);
    var_13 = wp::mul(var_1, var_1);
    var_14 = wp::dot(var_8, var_8);
    var_15 = wp::sub(var_13, var_14);
    var_16 = wp::mul(var_15, var_vec);
    var_17 = wp::add(var_12, var_16);
    // r = r + 2.0 * s * wp.cross(u, vec)                                                     <L 48>
    var_19 = wp::mul(var_18, var_1);
    var_20 = wp::cross(var_8, var_vec);
    var_21 = wp::mul(var_19, var_20);
    var_22 = wp::add(var_17, var_21);
    // return r                                                                               <L 49>
    return var_22;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:161
static wp::vec_t<3, wp::float32> quat_to_vel_0(
    wp::quat_t<wp::float32> var_quat)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    wp::float32 var_1;
    const wp::int32 var_2 = 2;
    wp::float32 var_3;
    const wp::int32 var_4 = 3;
    wp::float32 var_5;
    wp::vec_t<3, wp::float32> var_6;
    wp::float32 var_7;
    const wp::float32 var_8 = 0.0;
    bool var_9;
    const wp::float32 var_10 = 0.0;
    wp::vec_t<3, wp::float32> var_11;
    const wp::float32 var_12 = 2.0;
    const wp::int32 var_13 = 0;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::float32 var_17 = 3.141592653589793;
    bool var_18;
    const wp::float32 var_19 = 2.0;
    const wp::float32 var_20 = 3.141592653589793;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32> var_25;
    //---------
    // forward
    // def quat_to_vel(quat: wp.quat) -> wp.vec3:                                             <L 162>
    // axis = wp.vec3(quat[1], quat[2], quat[3])                                              <L 163>
    var_1 = wp::extract(var_quat, var_0);
    var_3 = wp::extract(var_quat, var_2);
    var_5 = wp::extract(var_quat, var_4);
    var_6 = wp::vec_t<3, wp::float32>(var_1, var_3, var_5);
    // sin_a_2 = wp.norm_l2(axis)                                                             <L 164>
    var_7 = norm_l2_0(var_6);
    // if sin_a_2 == 0.0:                                                                     <L 166>
    var_9 = (var_7 == var_8);
    if (var_9) {
        // return wp.vec3(0.0)                                                                <L 167>
        var_11 = wp::vec_t<3, wp::float32>(var_10);
        return var_11;
    }
    // speed = 2.0 * wp.atan2(sin_a_2, quat[0])                                               <L 169>
    var_14 = wp::extract(var_quat, var_13);
    var_15 = wp::atan2(var_7, var_14);
    var_16 = wp::mul(var_12, var_15);
    // if speed > wp.pi:                                                                      <L 171>
    var_18 = (var_16 > var_17);
    if (var_18) {
        // speed -= 2.0 * wp.pi                                                               <L 172>
        var_21 = wp::mul(var_19, var_20);
        var_22 = wp::sub(var_16, var_21);
    }
    var_23 = wp::where(var_18, var_22, var_16);
    // return axis * speed / sin_a_2                                                          <L 174>
    var_24 = wp::mul(var_6, var_23);
    var_25 = wp::div(var_24, var_7);
    return var_25;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static wp::vec_t<3, wp::float32> safe_div_0(
    wp::vec_t<3, wp::float32> var_x,
    wp::float32 var_y)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    bool var_1;
    const wp::float32 var_2 = 1e-15;
    const wp::float32 var_3 = 1e-15;
    wp::float32 var_4;
    wp::vec_t<3, wp::float32> var_5;
    //---------
    // forward
    // def safe_div(x: Any, y: Any) -> Any:                                                   <L 1>
    // return x / wp.where(y != 0.0, y, types.MJ_MINVAL)                                      <L 2>
    var_1 = (var_y != var_0);
    var_4 = wp::where(var_1, var_y, var_3);
    var_5 = wp::div(var_x, var_4);
    return var_5;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1204
static void jac_dof_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::int32> var_body_rootid,
    wp::array_t<wp::int32> var_dof_bodyid,
    wp::array_t<wp::int32> var_body_isdofancestor,
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in,
    wp::vec_t<3, wp::float32> var_point,
    wp::int32 var_bodyid,
    wp::int32 var_dofid,
    wp::int32 var_worldid,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    const wp::int32 var_3 = 2;
    wp::int32 var_4;
    const wp::float32 var_5 = 0.0;
    wp::vec_t<3, wp::float32> var_6;
    const wp::float32 var_7 = 0.0;
    wp::vec_t<3, wp::float32> var_8;
    wp::int32* var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::vec_t<3, wp::float32>* var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<3, wp::float32> var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::vec_t<6, wp::float32>* var_17;
    wp::vec_t<6, wp::float32> var_18;
    const wp::int32 var_19 = 2;
    wp::vec_t<6, wp::float32> var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32> var_25;
    //---------
    // forward
    // def jac_dof(                                                                           <L 1205>
    // if body_isdofancestor[bodyid, dofid] == 0:                                             <L 1220>
    var_0 = wp::address(var_body_isdofancestor, var_bodyid, var_dofid);
    var_4 = wp::load(var_0, var_body_isdofancestor, var_3);
    var_2 = (var_4 == var_1);
    if (var_2) {
        // return wp.vec3(0.0), wp.vec3(0.0)                                                  <L 1221>
        var_6 = wp::vec_t<3, wp::float32>(var_5);
        var_8 = wp::vec_t<3, wp::float32>(var_7);
        ret_0 = var_6;
        ret_1 = var_8;
        return;
    }
    // offset = point - wp.vec3(subtree_com_in[worldid, body_rootid[bodyid]])                 <L 1223>
    var_9 = wp::address(var_body_rootid, var_bodyid);
    var_11 = wp::load(var_9, var_body_rootid, var_10);
    var_12 = wp::address(var_subtree_com_in, var_worldid, var_11);
    var_15 = wp::load(var_12, var_subtree_com_in, var_14);
    var_13 = wp::vec_t<3, wp::float32>(var_15);
    var_16 = wp::sub(var_point, var_13);
    // cdof = cdof_in[worldid, dofid]                                                         <L 1225>
    var_17 = wp::address(var_cdof_in, var_worldid, var_dofid);
    var_20 = wp::load(var_17, var_cdof_in, var_19);
    var_18 = wp::copy(var_20);
    // cdof_ang = wp.spatial_top(cdof)                                                        <L 1226>
    var_21 = wp::spatial_top(var_18);
    // cdof_lin = wp.spatial_bottom(cdof)                                                     <L 1227>
    var_22 = wp::spatial_bottom(var_18);
    // jacp = cdof_lin + wp.cross(cdof_ang, offset)                                           <L 1229>
    var_23 = wp::cross(var_21, var_16);
    var_24 = wp::add(var_22, var_23);
    // jacr = cdof_ang                                                                        <L 1230>
    var_25 = wp::copy(var_21);
    // return jacp, jacr                                                                      <L 1232>
    ret_0 = var_24;
    ret_1 = var_25;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:23
static wp::quat_t<wp::float32> mul_quat_0(
    wp::quat_t<wp::float32> var_u,
    wp::quat_t<wp::float32> var_v)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 0;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 2;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 3;
    wp::float32 var_18;
    const wp::int32 var_19 = 3;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 0;
    wp::float32 var_24;
    const wp::int32 var_25 = 1;
    wp::float32 var_26;
    wp::float32 var_27;
    const wp::int32 var_28 = 1;
    wp::float32 var_29;
    const wp::int32 var_30 = 0;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::int32 var_34 = 2;
    wp::float32 var_35;
    const wp::int32 var_36 = 3;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    const wp::int32 var_40 = 3;
    wp::float32 var_41;
    const wp::int32 var_42 = 2;
    wp::float32 var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    const wp::int32 var_46 = 0;
    wp::float32 var_47;
    const wp::int32 var_48 = 2;
    wp::float32 var_49;
    wp::float32 var_50;
    const wp::int32 var_51 = 1;
    wp::float32 var_52;
    const wp::int32 var_53 = 3;
    wp::float32 var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    const wp::int32 var_57 = 2;
    wp::float32 var_58;
    const wp::int32 var_59 = 0;
    wp::float32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    const wp::int32 var_63 = 3;
    wp::float32 var_64;
    const wp::int32 var_65 = 1;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::float32 var_68;
    const wp::int32 var_69 = 0;
    wp::float32 var_70;
    const wp::int32 var_71 = 3;
    wp::float32 var_72;
    wp::float32 var_73;
    const wp::int32 var_74 = 1;
    wp::float32 var_75;
    const wp::int32 var_76 = 2;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    const wp::int32 var_80 = 2;
    wp::float32 var_81;
    const wp::int32 var_82 = 1;
    wp::float32 var_83;
    wp::float32 var_84;
    wp::float32 var_85;
    const wp::int32 var_86 = 3;
    wp::float32 var_87;
    const wp::int32 var_88 = 0;
    wp::float32 var_89;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::quat_t<wp::float32> var_92;
    //---------
    // forward
    // def mul_quat(u: wp.quat, v: wp.quat) -> wp.quat:                                       <L 24>
    // return wp.quat(                                                                        <L 25>
    // u[0] * v[0] - u[1] * v[1] - u[2] * v[2] - u[3] * v[3],                                 <L 26>
    var_1 = wp::extract(var_u, var_0);
    var_3 = wp::extract(var_v, var_2);
    var_4 = wp::mul(var_1, var_3);
    var_6 = wp::extract(var_u, var_5);
    var_8 = wp::extract(var_v, var_7);
    var_9 = wp::mul(var_6, var_8);
    var_10 = wp::sub(var_4, var_9);
    var_12 = wp::extract(var_u, var_11);
    var_14 = wp::extract(var_v, var_13);
    var_15 = wp::mul(var_12, var_14);
    var_16 = wp::sub(var_10, var_15);
    var_18 = wp::extract(var_u, var_17);
    var_20 = wp::extract(var_v, var_19);
    var_21 = wp::mul(var_18, var_20);
    var_22 = wp::sub(var_16, var_21);
    // u[0] * v[1] + u[1] * v[0] + u[2] * v[3] - u[3] * v[2],                                 <L 27>
    var_24 = wp::extract(var_u, var_23);
    var_26 = wp::extract(var_v, var_25);
    var_27 = wp::mul(var_24, var_26);
    var_29 = wp::extract(var_u, var_28);
    var_31 = wp::extract(var_v, var_30);
    var_32 = wp::mul(var_29, var_31);
    var_33 = wp::add(var_27, var_32);
    var_35 = wp::extract(var_u, var_34);
    var_37 = wp::extract(var_v, var_36);
    var_38 = wp::mul(var_35, var_37);
    var_39 = wp::add(var_33, var_38);
    var_41 = wp::extract(var_u, var_40);
    var_43 = wp::extract(var_v, var_42);
    var_44 = wp::mul(var_41, var_43);
    var_45 = wp::sub(var_39, var_44);
    // u[0] * v[2] - u[1] * v[3] + u[2] * v[0] + u[3] * v[1],                                 <L 28>
    var_47 = wp::extract(var_u, var_46);
    var_49 = wp::extract(var_v, var_48);
    var_50 = wp::mul(var_47, var_49);
    var_52 = wp::extract(var_u, var_51);
    var_54 = wp::extract(var_v, var_53);
    var_55 = wp::mul(var_52, var_54);
    var_56 = wp::sub(var_50, var_55);
    var_58 = wp::extract(var_u, var_57);
    var_60 = wp::extract(var_v, var_59);
    var_61 = wp::mul(var_58, var_60);
    var_62 = wp::add(var_56, var_61);
    var_64 = wp::extract(var_u, var_63);
    var_66 = wp::extract(var_v, var_65);
    var_67 = wp::mul(var_64, var_66);
    var_68 = wp::add(var_62, var_67);
    // u[0] * v[3] + u[1] * v[2] - u[2] * v[1] + u[3] * v[0],                                 <L 29>
    var_70 = wp::extract(var_u, var_69);
    var_72 = wp::extract(var_v, var_71);
    var_73 = wp::mul(var_70, var_72);
    var_75 = wp::extract(var_u, var_74);
    var_77 = wp::extract(var_v, var_76);
    var_78 = wp::mul(var_75, var_77);
    var_79 = wp::add(var_73, var_78);
    var_81 = wp::extract(var_u, var_80);
    var_83 = wp::extract(var_v, var_82);
    var_84 = wp::mul(var_81, var_83);
    var_85 = wp::sub(var_79, var_84);
    var_87 = wp::extract(var_u, var_86);
    var_89 = wp::extract(var_v, var_88);
    var_90 = wp::mul(var_87, var_89);
    var_91 = wp::add(var_85, var_90);
    var_92 = wp::quat_t<wp::float32>(var_22, var_45, var_68, var_91);
    return var_92;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:177
static wp::vec_t<3, wp::float32> quat_sub_0(
    wp::quat_t<wp::float32> var_qa,
    wp::quat_t<wp::float32> var_qb)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 2;
    wp::float32 var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 3;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::quat_t<wp::float32> var_11;
    wp::quat_t<wp::float32> var_12;
    wp::vec_t<3, wp::float32> var_13;
    //---------
    // forward
    // def quat_sub(qa: wp.quat, qb: wp.quat) -> wp.vec3:                                     <L 178>
    // qneg = wp.quat(qb[0], -qb[1], -qb[2], -qb[3])                                          <L 181>
    var_1 = wp::extract(var_qb, var_0);
    var_3 = wp::extract(var_qb, var_2);
    var_4 = wp::neg(var_3);
    var_6 = wp::extract(var_qb, var_5);
    var_7 = wp::neg(var_6);
    var_9 = wp::extract(var_qb, var_8);
    var_10 = wp::neg(var_9);
    var_11 = wp::quat_t<wp::float32>(var_1, var_4, var_7, var_10);
    // qdif = mul_quat(qneg, qa)                                                              <L 182>
    var_12 = mul_quat_0(var_11, var_qa);
    // return quat_to_vel(qdif)                                                               <L 185>
    var_13 = quat_to_vel_0(var_12);
    return var_13;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:115
static void adj_quat_inv_0(
    wp::quat_t<wp::float32> var_quat,
    wp::quat_t<wp::float32> & adj_quat,
    wp::quat_t<wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:44
static void adj_rot_vec_quat_0(
    wp::vec_t<3, wp::float32> var_vec,
    wp::quat_t<wp::float32> var_quat,
    wp::vec_t<3, wp::float32> & adj_vec,
    wp::quat_t<wp::float32> & adj_quat,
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:161
static void adj_quat_to_vel_0(
    wp::quat_t<wp::float32> var_quat,
    wp::quat_t<wp::float32> & adj_quat,
    wp::vec_t<3, wp::float32> & adj_ret)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static void adj_safe_div_0(
    wp::vec_t<3, wp::float32> var_x,
    wp::float32 var_y,
    wp::vec_t<3, wp::float32> & adj_x,
    wp::float32 & adj_y,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1204
static void adj_jac_dof_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::int32> var_body_rootid,
    wp::array_t<wp::int32> var_dof_bodyid,
    wp::array_t<wp::int32> var_body_isdofancestor,
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in,
    wp::vec_t<3, wp::float32> var_point,
    wp::int32 var_bodyid,
    wp::int32 var_dofid,
    wp::int32 var_worldid,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::array_t<wp::int32> & adj_body_parentid,
    wp::array_t<wp::int32> & adj_body_rootid,
    wp::array_t<wp::int32> & adj_dof_bodyid,
    wp::array_t<wp::int32> & adj_body_isdofancestor,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_subtree_com_in,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_cdof_in,
    wp::vec_t<3, wp::float32> & adj_point,
    wp::int32 & adj_bodyid,
    wp::int32 & adj_dofid,
    wp::int32 & adj_worldid,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:23
static void adj_mul_quat_0(
    wp::quat_t<wp::float32> var_u,
    wp::quat_t<wp::float32> var_v,
    wp::quat_t<wp::float32> & adj_u,
    wp::quat_t<wp::float32> & adj_v,
    wp::quat_t<wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:177
static void adj_quat_sub_0(
    wp::quat_t<wp::float32> var_qa,
    wp::quat_t<wp::float32> var_qb,
    wp::quat_t<wp::float32> & adj_qa,
    wp::quat_t<wp::float32> & adj_qb,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__transmission__locals__kernel_380248c8 {
    wp::int32 nv;
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> body_weldid;
    wp::array_t<wp::int32> body_dofnum;
    wp::array_t<wp::int32> body_dofadr;
    wp::array_t<wp::int32> jnt_type;
    wp::array_t<wp::int32> jnt_qposadr;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::int32> dof_bodyid;
    wp::array_t<wp::int32> dof_parentid;
    wp::array_t<wp::int32> site_bodyid;
    wp::array_t<wp::quat_t<wp::float32>> site_quat;
    wp::array_t<wp::int32> ten_J_rownnz;
    wp::array_t<wp::int32> ten_J_rowadr;
    wp::array_t<wp::int32> ten_J_colind;
    wp::array_t<wp::int32> actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> actuator_trnid;
    wp::array_t<wp::float32> actuator_cranklength;
    wp::array_t<wp::vec_t<6, wp::float32>> actuator_gear;
    wp::array_t<wp::int32> body_isdofancestor;
    wp::array_t<wp::float32> qpos_in;
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> site_xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> site_xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::float32> ten_J_in;
    wp::array_t<wp::float32> ten_length_in;
    wp::array_t<wp::int32> moment_nnz;
    wp::array_t<wp::float32> actuator_length_out;
    wp::array_t<wp::int32> moment_rownnz_out;
    wp::array_t<wp::int32> moment_rowadr_out;
    wp::array_t<wp::int32> moment_colind_out;
    wp::array_t<wp::float32> actuator_moment_out;
};


template <bool wp_linear_contiguous>
static void _transmission__locals__kernel_380248c8_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__transmission__locals__kernel_380248c8 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nv = _wp_args->nv;
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_body_weldid = _wp_args->body_weldid;
    wp::array_t<wp::int32> var_body_dofnum = _wp_args->body_dofnum;
    wp::array_t<wp::int32> var_body_dofadr = _wp_args->body_dofadr;
    wp::array_t<wp::int32> var_jnt_type = _wp_args->jnt_type;
    wp::array_t<wp::int32> var_jnt_qposadr = _wp_args->jnt_qposadr;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::int32> var_dof_bodyid = _wp_args->dof_bodyid;
    wp::array_t<wp::int32> var_dof_parentid = _wp_args->dof_parentid;
    wp::array_t<wp::int32> var_site_bodyid = _wp_args->site_bodyid;
    wp::array_t<wp::quat_t<wp::float32>> var_site_quat = _wp_args->site_quat;
    wp::array_t<wp::int32> var_ten_J_rownnz = _wp_args->ten_J_rownnz;
    wp::array_t<wp::int32> var_ten_J_rowadr = _wp_args->ten_J_rowadr;
    wp::array_t<wp::int32> var_ten_J_colind = _wp_args->ten_J_colind;
    wp::array_t<wp::int32> var_actuator_trntype = _wp_args->actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid = _wp_args->actuator_trnid;
    wp::array_t<wp::float32> var_actuator_cranklength = _wp_args->actuator_cranklength;
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear = _wp_args->actuator_gear;
    wp::array_t<wp::int32> var_body_isdofancestor = _wp_args->body_isdofancestor;
    wp::array_t<wp::float32> var_qpos_in = _wp_args->qpos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_site_xpos_in = _wp_args->site_xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_site_xmat_in = _wp_args->site_xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::float32> var_ten_J_in = _wp_args->ten_J_in;
    wp::array_t<wp::float32> var_ten_length_in = _wp_args->ten_length_in;
    wp::array_t<wp::int32> var_moment_nnz = _wp_args->moment_nnz;
    wp::array_t<wp::float32> var_actuator_length_out = _wp_args->actuator_length_out;
    wp::array_t<wp::int32> var_moment_rownnz_out = _wp_args->moment_rownnz_out;
    wp::array_t<wp::int32> var_moment_rowadr_out = _wp_args->moment_rowadr_out;
    wp::array_t<wp::int32> var_moment_colind_out = _wp_args->moment_colind_out;
    wp::array_t<wp::float32> var_actuator_moment_out = _wp_args->actuator_moment_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 0;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::int32 var_10;
    wp::vec_t<6, wp::float32>* var_11;
    wp::vec_t<6, wp::float32> var_12;
    const wp::int32 var_13 = 2;
    wp::vec_t<6, wp::float32> var_14;
    bool var_15;
    const wp::int32 var_16 = 0;
    bool var_17;
    const wp::int32 var_18 = 1;
    bool var_19;
    wp::array_t<wp::float32> var_20;
    wp::vec_t<2, wp::int32>* var_21;
    const wp::int32 var_22 = 0;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::vec_t<2, wp::int32> var_25;
    wp::int32* var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 1;
    wp::int32 var_37;
    const wp::int32 var_38 = 0;
    bool var_39;
    const wp::int32 var_40 = 6;
    const wp::int32 var_41 = 6;
    wp::int32 var_42;
    const wp::int32 var_43 = 0;
    wp::int32 var_44;
    const wp::int32 var_45 = 0;
    wp::int32 var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    const wp::int32 var_49 = 1;
    wp::int32 var_50;
    const wp::int32 var_51 = 2;
    wp::int32 var_52;
    const wp::int32 var_53 = 2;
    wp::int32 var_54;
    const wp::int32 var_55 = 3;
    wp::int32 var_56;
    const wp::int32 var_57 = 3;
    wp::int32 var_58;
    const wp::int32 var_59 = 4;
    wp::int32 var_60;
    const wp::int32 var_61 = 4;
    wp::int32 var_62;
    const wp::int32 var_63 = 5;
    wp::int32 var_64;
    const wp::int32 var_65 = 5;
    wp::int32 var_66;
    const wp::float32 var_67 = 0.0;
    const wp::int32 var_68 = 1;
    bool var_69;
    const wp::int32 var_70 = 3;
    wp::int32 var_71;
    wp::float32* var_72;
    const wp::int32 var_73 = 4;
    wp::int32 var_74;
    wp::float32* var_75;
    const wp::int32 var_76 = 5;
    wp::int32 var_77;
    wp::float32* var_78;
    const wp::int32 var_79 = 6;
    wp::int32 var_80;
    wp::float32* var_81;
    wp::quat_t<wp::float32> var_82;
    const wp::int32 var_83 = 1;
    wp::float32 var_84;
    const wp::int32 var_85 = 1;
    wp::float32 var_86;
    const wp::int32 var_87 = 1;
    wp::float32 var_88;
    const wp::int32 var_89 = 1;
    wp::float32 var_90;
    wp::quat_t<wp::float32> var_91;
    wp::quat_t<wp::float32> var_92;
    wp::vec_t<3, wp::float32> var_93;
    wp::vec_t<3, wp::float32> var_94;
    const wp::int32 var_95 = 0;
    wp::float32 var_96;
    const wp::int32 var_97 = 0;
    wp::int32 var_98;
    const wp::int32 var_99 = 1;
    wp::float32 var_100;
    const wp::int32 var_101 = 1;
    wp::int32 var_102;
    const wp::int32 var_103 = 2;
    wp::float32 var_104;
    const wp::int32 var_105 = 2;
    wp::int32 var_106;
    const wp::int32 var_107 = 0;
    wp::float32 var_108;
    const wp::int32 var_109 = 3;
    wp::int32 var_110;
    const wp::int32 var_111 = 1;
    wp::float32 var_112;
    const wp::int32 var_113 = 4;
    wp::int32 var_114;
    const wp::int32 var_115 = 2;
    wp::float32 var_116;
    const wp::int32 var_117 = 5;
    wp::int32 var_118;
    const wp::int32 var_119 = 0;
    wp::float32 var_120;
    const wp::int32 var_121 = 0;
    wp::int32 var_122;
    const wp::int32 var_123 = 1;
    wp::float32 var_124;
    const wp::int32 var_125 = 1;
    wp::int32 var_126;
    const wp::int32 var_127 = 2;
    wp::float32 var_128;
    const wp::int32 var_129 = 2;
    wp::int32 var_130;
    const wp::int32 var_131 = 3;
    wp::float32 var_132;
    const wp::int32 var_133 = 3;
    wp::int32 var_134;
    const wp::int32 var_135 = 4;
    wp::float32 var_136;
    const wp::int32 var_137 = 4;
    wp::int32 var_138;
    const wp::int32 var_139 = 5;
    wp::float32 var_140;
    const wp::int32 var_141 = 5;
    wp::int32 var_142;
    const wp::int32 var_143 = 1;
    bool var_144;
    const wp::int32 var_145 = 0;
    wp::int32 var_146;
    wp::float32* var_147;
    const wp::int32 var_148 = 1;
    wp::int32 var_149;
    wp::float32* var_150;
    const wp::int32 var_151 = 2;
    wp::int32 var_152;
    wp::float32* var_153;
    const wp::int32 var_154 = 3;
    wp::int32 var_155;
    wp::float32* var_156;
    wp::quat_t<wp::float32> var_157;
    const wp::int32 var_158 = 1;
    wp::float32 var_159;
    const wp::int32 var_160 = 1;
    wp::float32 var_161;
    const wp::int32 var_162 = 1;
    wp::float32 var_163;
    const wp::int32 var_164 = 1;
    wp::float32 var_165;
    wp::quat_t<wp::float32> var_166;
    wp::vec_t<3, wp::float32> var_167;
    wp::vec_t<3, wp::float32> var_168;
    const wp::int32 var_169 = 1;
    bool var_170;
    wp::quat_t<wp::float32> var_171;
    wp::vec_t<3, wp::float32> var_172;
    wp::vec_t<3, wp::float32> var_173;
    wp::float32 var_174;
    const wp::int32 var_175 = 3;
    wp::int32 var_176;
    const wp::int32 var_177 = 0;
    wp::int32 var_178;
    wp::int32 var_179;
    wp::float32 var_180;
    const wp::int32 var_181 = 1;
    wp::int32 var_182;
    wp::int32 var_183;
    wp::float32 var_184;
    const wp::int32 var_185 = 2;
    wp::int32 var_186;
    wp::int32 var_187;
    wp::float32 var_188;
    bool var_189;
    const wp::int32 var_190 = 2;
    bool var_191;
    const wp::int32 var_192 = 3;
    bool var_193;
    wp::float32* var_194;
    const wp::int32 var_195 = 0;
    wp::float32 var_196;
    wp::float32 var_197;
    const wp::int32 var_198 = 1;
    wp::float32 var_199;
    const wp::int32 var_200 = 1;
    wp::int32 var_201;
    const wp::int32 var_202 = 0;
    wp::float32 var_203;
    const wp::str var_204 = "unrecognized joint type";
    wp::int32 var_205;
    wp::int32 var_206;
    wp::int32 var_207;
    wp::quat_t<wp::float32> var_208;
    wp::vec_t<3, wp::float32> var_209;
    const wp::int32 var_210 = 2;
    bool var_211;
    wp::vec_t<2, wp::int32>* var_212;
    wp::vec_t<2, wp::int32> var_213;
    const wp::int32 var_214 = 1;
    wp::vec_t<2, wp::int32> var_215;
    const wp::int32 var_216 = 0;
    wp::int32 var_217;
    const wp::int32 var_218 = 1;
    wp::int32 var_219;
    const wp::int32 var_220 = 0;
    wp::float32 var_221;
    wp::shape_t* var_222;
    const wp::int32 var_223 = 0;
    wp::int32 var_224;
    wp::shape_t var_225;
    wp::int32 var_226;
    wp::float32* var_227;
    wp::float32 var_228;
    const wp::int32 var_229 = 2;
    wp::float32 var_230;
    wp::mat_t<3, 3, wp::float32>* var_231;
    wp::mat_t<3, 3, wp::float32> var_232;
    const wp::int32 var_233 = 2;
    wp::mat_t<3, 3, wp::float32> var_234;
    const wp::int32 var_235 = 0;
    const wp::int32 var_236 = 2;
    wp::float32 var_237;
    const wp::int32 var_238 = 1;
    const wp::int32 var_239 = 2;
    wp::float32 var_240;
    const wp::int32 var_241 = 2;
    const wp::int32 var_242 = 2;
    wp::float32 var_243;
    wp::vec_t<3, wp::float32> var_244;
    wp::vec_t<3, wp::float32>* var_245;
    wp::vec_t<3, wp::float32> var_246;
    const wp::int32 var_247 = 2;
    wp::vec_t<3, wp::float32> var_248;
    wp::vec_t<3, wp::float32>* var_249;
    wp::vec_t<3, wp::float32> var_250;
    const wp::int32 var_251 = 2;
    wp::vec_t<3, wp::float32> var_252;
    wp::vec_t<3, wp::float32> var_253;
    wp::float32 var_254;
    wp::float32 var_255;
    wp::float32 var_256;
    wp::float32 var_257;
    wp::float32 var_258;
    wp::float32 var_259;
    const wp::int32 var_260 = 1;
    const wp::float32 var_261 = 0.0;
    bool var_262;
    const wp::int32 var_263 = 0;
    const wp::float32 var_264 = 0.0;
    wp::float32 var_265;
    wp::float32 var_266;
    wp::float32 var_267;
    wp::int32 var_268;
    wp::float32 var_269;
    wp::float32 var_270;
    wp::float32 var_271;
    const wp::int32 var_272 = 1;
    bool var_273;
    const wp::float32 var_274 = 1.0;
    wp::float32 var_275;
    wp::float32 var_276;
    wp::vec_t<3, wp::float32> var_277;
    wp::vec_t<3, wp::float32> var_278;
    wp::vec_t<3, wp::float32> var_279;
    wp::vec_t<3, wp::float32> var_280;
    wp::vec_t<3, wp::float32> var_281;
    wp::vec_t<3, wp::float32> var_282;
    wp::vec_t<3, wp::float32> var_283;
    wp::vec_t<3, wp::float32> var_284;
    wp::int32* var_285;
    const wp::int32 var_286 = 1;
    wp::int32 var_287;
    wp::int32* var_288;
    wp::int32 var_289;
    const wp::int32 var_290 = 1;
    wp::int32 var_291;
    wp::int32* var_292;
    const wp::int32 var_293 = 1;
    wp::int32 var_294;
    wp::int32* var_295;
    wp::int32 var_296;
    const wp::int32 var_297 = 1;
    wp::int32 var_298;
    const wp::int32 var_299 = -1;
    wp::int32 var_300;
    const wp::int32 var_301 = -1;
    wp::int32 var_302;
    const wp::int32 var_303 = 0;
    bool var_304;
    wp::int32* var_305;
    wp::int32* var_306;
    wp::int32 var_307;
    const wp::int32 var_308 = 1;
    wp::int32 var_309;
    const wp::int32 var_310 = 1;
    wp::int32 var_311;
    const wp::int32 var_312 = 1;
    wp::int32 var_313;
    wp::int32 var_314;
    const wp::int32 var_315 = 0;
    bool var_316;
    wp::int32* var_317;
    wp::int32* var_318;
    wp::int32 var_319;
    const wp::int32 var_320 = 1;
    wp::int32 var_321;
    const wp::int32 var_322 = 1;
    wp::int32 var_323;
    const wp::int32 var_324 = 1;
    wp::int32 var_325;
    wp::int32 var_326;
    wp::int32 var_327;
    wp::int32 var_328;
    const wp::int32 var_329 = 0;
    wp::int32 var_330;
    bool var_331;
    const wp::int32 var_332 = 0;
    bool var_333;
    const wp::int32 var_334 = 0;
    bool var_335;
    wp::int32 var_336;
    const wp::int32 var_337 = 1;
    wp::int32 var_338;
    bool var_339;
    wp::int32* var_340;
    wp::int32 var_341;
    const wp::int32 var_342 = 1;
    wp::int32 var_343;
    wp::int32 var_344;
    bool var_345;
    wp::int32* var_346;
    wp::int32 var_347;
    const wp::int32 var_348 = 1;
    wp::int32 var_349;
    wp::int32 var_350;
    wp::int32 var_351;
    wp::int32 var_352;
    wp::int32 var_353;
    const wp::int32 var_354 = 1;
    wp::int32 var_355;
    bool var_356;
    const wp::int32 var_357 = 0;
    bool var_358;
    const wp::int32 var_359 = 0;
    bool var_360;
    wp::int32 var_361;
    wp::int32* var_362;
    wp::vec_t<3, wp::float32> var_363;
    wp::vec_t<3, wp::float32> var_364;
    const wp::int32 var_365 = 1;
    wp::int32 var_366;
    wp::vec_t<3, wp::float32> var_367;
    wp::vec_t<3, wp::float32> var_368;
    wp::int32* var_369;
    wp::vec_t<3, wp::float32> var_370;
    wp::vec_t<3, wp::float32> var_371;
    const wp::int32 var_372 = 1;
    wp::int32 var_373;
    wp::vec_t<3, wp::float32> var_374;
    wp::float32 var_375;
    wp::float32 var_376;
    wp::float32 var_377;
    wp::int32 var_378;
    wp::float32 var_379;
    const wp::int32 var_380 = 1;
    wp::int32 var_381;
    bool var_382;
    wp::int32* var_383;
    wp::int32 var_384;
    const wp::int32 var_385 = 1;
    wp::int32 var_386;
    wp::int32 var_387;
    bool var_388;
    wp::int32* var_389;
    wp::int32 var_390;
    const wp::int32 var_391 = 1;
    wp::int32 var_392;
    wp::int32 var_393;
    const wp::int32 var_394 = 3;
    bool var_395;
    wp::vec_t<2, wp::int32>* var_396;
    const wp::int32 var_397 = 0;
    wp::int32 var_398;
    const wp::int32 var_399 = 1;
    wp::vec_t<2, wp::int32> var_400;
    const wp::int32 var_401 = 0;
    wp::float32 var_402;
    wp::float32* var_403;
    wp::float32 var_404;
    const wp::int32 var_405 = 2;
    wp::float32 var_406;
    wp::int32* var_407;
    wp::int32 var_408;
    const wp::int32 var_409 = 1;
    wp::int32 var_410;
    wp::int32* var_411;
    wp::int32 var_412;
    const wp::int32 var_413 = 1;
    wp::int32 var_414;
    wp::int32 var_415;
    wp::range_t var_416;
    wp::int32 var_417;
    wp::int32 var_418;
    wp::int32 var_419;
    wp::int32* var_420;
    wp::int32 var_421;
    const wp::int32 var_422 = 1;
    wp::int32 var_423;
    wp::float32* var_424;
    wp::float32 var_425;
    const wp::int32 var_426 = 2;
    wp::float32 var_427;
    const wp::int32 var_428 = 5;
    bool var_429;
    const wp::float32 var_430 = 0.0;
    wp::int32 var_431;
    wp::range_t var_432;
    wp::int32 var_433;
    wp::int32 var_434;
    const wp::float32 var_435 = 0.0;
    const wp::int32 var_436 = 4;
    bool var_437;
    wp::vec_t<2, wp::int32>* var_438;
    wp::vec_t<2, wp::int32> var_439;
    const wp::int32 var_440 = 1;
    wp::vec_t<2, wp::int32> var_441;
    const wp::int32 var_442 = 0;
    wp::int32 var_443;
    const wp::int32 var_444 = 1;
    wp::int32 var_445;
    wp::vec_t<6, wp::float32>* var_446;
    wp::vec_t<6, wp::float32> var_447;
    const wp::int32 var_448 = 2;
    wp::vec_t<6, wp::float32> var_449;
    wp::shape_t* var_450;
    const wp::int32 var_451 = 0;
    wp::int32 var_452;
    wp::shape_t var_453;
    wp::int32 var_454;
    wp::vec_t<3, wp::float32> var_455;
    wp::vec_t<3, wp::float32> var_456;
    const wp::int32 var_457 = -1;
    bool var_458;
    wp::mat_t<3, 3, wp::float32>* var_459;
    wp::mat_t<3, 3, wp::float32> var_460;
    const wp::int32 var_461 = 2;
    wp::mat_t<3, 3, wp::float32> var_462;
    wp::vec_t<3, wp::float32> var_463;
    wp::vec_t<3, wp::float32> var_464;
    wp::int32* var_465;
    const wp::int32 var_466 = 1;
    wp::int32 var_467;
    wp::int32* var_468;
    wp::int32 var_469;
    const wp::int32 var_470 = 1;
    wp::int32 var_471;
    const wp::int32 var_472 = -1;
    wp::int32 var_473;
    const wp::int32 var_474 = 0;
    bool var_475;
    wp::int32* var_476;
    wp::int32* var_477;
    wp::int32 var_478;
    const wp::int32 var_479 = 1;
    wp::int32 var_480;
    const wp::int32 var_481 = 1;
    wp::int32 var_482;
    const wp::int32 var_483 = 1;
    wp::int32 var_484;
    wp::int32 var_485;
    wp::int32 var_486;
    const wp::int32 var_487 = 0;
    wp::int32 var_488;
    const wp::int32 var_489 = 0;
    bool var_490;
    const wp::int32 var_491 = 1;
    wp::int32 var_492;
    wp::int32* var_493;
    wp::int32 var_494;
    const wp::int32 var_495 = 1;
    wp::int32 var_496;
    wp::int32 var_497;
    const wp::float32 var_498 = 0.0;
    wp::int32 var_499;
    const wp::int32 var_500 = 1;
    wp::int32 var_501;
    const wp::int32 var_502 = 0;
    bool var_503;
    wp::vec_t<3, wp::float32>* var_504;
    wp::int32* var_505;
    wp::vec_t<3, wp::float32> var_506;
    wp::vec_t<3, wp::float32> var_507;
    const wp::int32 var_508 = 2;
    wp::vec_t<3, wp::float32> var_509;
    const wp::int32 var_510 = 1;
    wp::int32 var_511;
    wp::float32 var_512;
    wp::float32 var_513;
    wp::float32 var_514;
    wp::int32 var_515;
    const wp::int32 var_516 = 1;
    wp::int32 var_517;
    wp::int32* var_518;
    wp::int32 var_519;
    const wp::int32 var_520 = 1;
    wp::int32 var_521;
    wp::int32* var_522;
    wp::int32 var_523;
    const wp::int32 var_524 = 1;
    wp::int32 var_525;
    wp::int32* var_526;
    wp::int32 var_527;
    const wp::int32 var_528 = 1;
    wp::int32 var_529;
    wp::int32* var_530;
    wp::int32 var_531;
    const wp::int32 var_532 = 1;
    wp::int32 var_533;
    wp::int32* var_534;
    wp::int32 var_535;
    const wp::int32 var_536 = 1;
    wp::int32 var_537;
    wp::int32* var_538;
    wp::int32* var_539;
    wp::int32 var_540;
    const wp::int32 var_541 = 1;
    wp::int32 var_542;
    const wp::int32 var_543 = 1;
    wp::int32 var_544;
    const wp::int32 var_545 = 1;
    wp::int32 var_546;
    wp::int32* var_547;
    wp::int32* var_548;
    wp::int32 var_549;
    const wp::int32 var_550 = 1;
    wp::int32 var_551;
    const wp::int32 var_552 = 1;
    wp::int32 var_553;
    const wp::int32 var_554 = 1;
    wp::int32 var_555;
    const wp::int32 var_556 = -1;
    bool var_557;
    const wp::int32 var_558 = 0;
    bool var_559;
    const wp::int32 var_560 = 0;
    bool var_561;
    bool var_562;
    bool var_563;
    wp::int32* var_564;
    wp::int32 var_565;
    const wp::int32 var_566 = 1;
    wp::int32 var_567;
    wp::int32* var_568;
    wp::int32 var_569;
    const wp::int32 var_570 = 1;
    wp::int32 var_571;
    wp::int32 var_572;
    wp::int32 var_573;
    bool var_574;
    const wp::int32 var_575 = -1;
    bool var_576;
    const wp::int32 var_577 = -1;
    bool var_578;
    wp::int32 var_579;
    wp::int32 var_580;
    bool var_581;
    wp::int32 var_582;
    wp::int32 var_583;
    wp::int32 var_584;
    bool var_585;
    const wp::int32 var_586 = 0;
    wp::float32 var_587;
    const wp::float32 var_588 = 0.0;
    bool var_589;
    const wp::int32 var_590 = 1;
    wp::float32 var_591;
    const wp::float32 var_592 = 0.0;
    bool var_593;
    const wp::int32 var_594 = 2;
    wp::float32 var_595;
    const wp::float32 var_596 = 0.0;
    bool var_597;
    bool var_598;
    bool var_599;
    const wp::int32 var_600 = 3;
    wp::float32 var_601;
    const wp::float32 var_602 = 0.0;
    bool var_603;
    const wp::int32 var_604 = 4;
    wp::float32 var_605;
    const wp::float32 var_606 = 0.0;
    bool var_607;
    const wp::int32 var_608 = 5;
    wp::float32 var_609;
    const wp::float32 var_610 = 0.0;
    bool var_611;
    bool var_612;
    wp::vec_t<3, wp::float32>* var_613;
    wp::vec_t<3, wp::float32> var_614;
    const wp::int32 var_615 = 2;
    wp::vec_t<3, wp::float32> var_616;
    wp::vec_t<3, wp::float32>* var_617;
    wp::vec_t<3, wp::float32> var_618;
    const wp::int32 var_619 = 2;
    wp::vec_t<3, wp::float32> var_620;
    wp::mat_t<3, 3, wp::float32>* var_621;
    wp::mat_t<3, 3, wp::float32> var_622;
    const wp::int32 var_623 = 2;
    wp::mat_t<3, 3, wp::float32> var_624;
    const wp::float32 var_625 = 0.0;
    wp::float32 var_626;
    bool var_627;
    wp::mat_t<3, 3, wp::float32> var_628;
    wp::vec_t<3, wp::float32> var_629;
    wp::vec_t<3, wp::float32> var_630;
    wp::float32 var_631;
    wp::float32 var_632;
    wp::vec_t<3, wp::float32> var_633;
    wp::float32 var_634;
    bool var_635;
    wp::quat_t<wp::float32>* var_636;
    wp::quat_t<wp::float32>* var_637;
    wp::quat_t<wp::float32> var_638;
    const wp::int32 var_639 = 2;
    wp::quat_t<wp::float32> var_640;
    const wp::int32 var_641 = 2;
    wp::quat_t<wp::float32> var_642;
    wp::quat_t<wp::float32>* var_643;
    wp::quat_t<wp::float32>* var_644;
    wp::quat_t<wp::float32> var_645;
    const wp::int32 var_646 = 2;
    wp::quat_t<wp::float32> var_647;
    const wp::int32 var_648 = 2;
    wp::quat_t<wp::float32> var_649;
    wp::vec_t<3, wp::float32> var_650;
    wp::float32 var_651;
    wp::float32 var_652;
    wp::vec_t<3, wp::float32> var_653;
    wp::float32 var_654;
    wp::vec_t<3, wp::float32> var_655;
    const wp::int32 var_656 = -1;
    wp::int32 var_657;
    const wp::int32 var_658 = -1;
    wp::int32 var_659;
    const wp::int32 var_660 = 0;
    bool var_661;
    wp::int32* var_662;
    wp::int32* var_663;
    wp::int32 var_664;
    const wp::int32 var_665 = 1;
    wp::int32 var_666;
    const wp::int32 var_667 = 1;
    wp::int32 var_668;
    const wp::int32 var_669 = 1;
    wp::int32 var_670;
    wp::int32 var_671;
    const wp::int32 var_672 = 0;
    bool var_673;
    wp::int32* var_674;
    wp::int32* var_675;
    wp::int32 var_676;
    const wp::int32 var_677 = 1;
    wp::int32 var_678;
    const wp::int32 var_679 = 1;
    wp::int32 var_680;
    const wp::int32 var_681 = 1;
    wp::int32 var_682;
    wp::int32 var_683;
    wp::int32 var_684;
    wp::int32 var_685;
    const wp::int32 var_686 = 0;
    wp::int32 var_687;
    bool var_688;
    const wp::int32 var_689 = 0;
    bool var_690;
    const wp::int32 var_691 = 0;
    bool var_692;
    wp::int32 var_693;
    bool var_694;
    bool var_695;
    bool var_696;
    const wp::int32 var_697 = 1;
    wp::int32 var_698;
    bool var_699;
    wp::int32* var_700;
    wp::int32 var_701;
    const wp::int32 var_702 = 1;
    wp::int32 var_703;
    wp::int32 var_704;
    bool var_705;
    wp::int32* var_706;
    wp::int32 var_707;
    const wp::int32 var_708 = 1;
    wp::int32 var_709;
    wp::int32 var_710;
    wp::int32 var_711;
    wp::int32 var_712;
    wp::int32 var_713;
    const wp::int32 var_714 = 1;
    wp::int32 var_715;
    bool var_716;
    const wp::int32 var_717 = 0;
    bool var_718;
    const wp::int32 var_719 = 0;
    bool var_720;
    wp::int32 var_721;
    bool var_722;
    bool var_723;
    bool var_724;
    wp::int32 var_725;
    wp::int32* var_726;
    wp::vec_t<3, wp::float32> var_727;
    wp::vec_t<3, wp::float32> var_728;
    const wp::int32 var_729 = 1;
    wp::int32 var_730;
    wp::int32* var_731;
    wp::vec_t<3, wp::float32> var_732;
    wp::vec_t<3, wp::float32> var_733;
    const wp::int32 var_734 = 1;
    wp::int32 var_735;
    const wp::float32 var_736 = 0.0;
    wp::float32 var_737;
    bool var_738;
    wp::vec_t<3, wp::float32> var_739;
    wp::float32 var_740;
    wp::float32 var_741;
    wp::float32 var_742;
    bool var_743;
    wp::vec_t<3, wp::float32> var_744;
    wp::float32 var_745;
    wp::float32 var_746;
    wp::float32 var_747;
    wp::int32 var_748;
    const wp::int32 var_749 = 1;
    wp::int32 var_750;
    bool var_751;
    wp::int32* var_752;
    wp::int32 var_753;
    const wp::int32 var_754 = 1;
    wp::int32 var_755;
    wp::int32 var_756;
    bool var_757;
    wp::int32* var_758;
    wp::int32 var_759;
    const wp::int32 var_760 = 1;
    wp::int32 var_761;
    wp::int32 var_762;
    wp::vec_t<3, wp::float32> var_763;
    wp::vec_t<3, wp::float32> var_764;
    wp::int32 var_765;
    wp::int32 var_766;
    wp::int32 var_767;
    wp::int32 var_768;
    wp::int32 var_769;
    wp::vec_t<3, wp::float32> var_770;
    wp::vec_t<3, wp::float32> var_771;
    wp::float32 var_772;
    wp::int32 var_773;
    const wp::str var_774 = "unhandled transmission type %d\n";
    wp::vec_t<6, wp::float32> var_775;
    wp::vec_t<6, wp::float32> var_776;
    wp::int32 var_777;
    wp::int32 var_778;
    wp::vec_t<6, wp::float32> var_779;
    wp::vec_t<6, wp::float32> var_780;
    wp::vec_t<2, wp::int32> var_781;
    wp::float32 var_782;
    wp::mat_t<3, 3, wp::float32> var_783;
    wp::vec_t<3, wp::float32> var_784;
    wp::float32 var_785;
    wp::int32 var_786;
    wp::int32 var_787;
    wp::int32 var_788;
    wp::int32 var_789;
    wp::int32 var_790;
    wp::int32 var_791;
    wp::int32 var_792;
    wp::int32 var_793;
    wp::int32 var_794;
    wp::vec_t<3, wp::float32> var_795;
    wp::vec_t<3, wp::float32> var_796;
    wp::float32 var_797;
    wp::int32 var_798;
    wp::vec_t<6, wp::float32> var_799;
    wp::int32 var_800;
    wp::quat_t<wp::float32> var_801;
    wp::int32 var_802;
    wp::int32 var_803;
    //---------
    // forward
    // def kernel(                                                                            <L 3158>
    // worldid, actid = wp.tid()                                                              <L 3199>
    builtin_tid2d(var_0, var_1);
    // trntype = actuator_trntype[actid]                                                      <L 3200>
    var_2 = wp::address(var_actuator_trntype, var_1);
    var_5 = wp::load(var_2, var_actuator_trntype, var_4);
    var_3 = wp::copy(var_5);
    // actuator_gear_id = worldid % actuator_gear.shape[0]                                    <L 3201>
    var_6 = &(var_actuator_gear.shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    var_10 = wp::mod(var_0, var_8);
    // gear = actuator_gear[actuator_gear_id, actid]                                          <L 3202>
    var_11 = wp::address(var_actuator_gear, var_10, var_1);
    var_14 = wp::load(var_11, var_actuator_gear, var_13);
    var_12 = wp::copy(var_14);
    // if trntype == TrnType.JOINT or trntype == TrnType.JOINTINPARENT:                       <L 3203>
    var_17 = (var_3 == var_16);
    var_15 = var_17;
    if (!var_15) {
        var_19 = (var_3 == var_18);
        var_15 = var_15 || var_19;
    }
    if (var_15) {
        // qpos = qpos_in[worldid]                                                            <L 3204>
        var_20 = wp::view(var_qpos_in, var_0);
        // jntid = actuator_trnid[actid][0]                                                   <L 3205>
        var_21 = wp::address(var_actuator_trnid, var_1);
        var_25 = wp::load(var_21, var_actuator_trnid, var_24);
        var_23 = wp::extract(var_25, var_22);
        // jnt_typ = jnt_type[jntid]                                                          <L 3206>
        var_26 = wp::address(var_jnt_type, var_23);
        var_29 = wp::load(var_26, var_jnt_type, var_28);
        var_27 = wp::copy(var_29);
        // qadr = jnt_qposadr[jntid]                                                          <L 3207>
        var_30 = wp::address(var_jnt_qposadr, var_23);
        var_33 = wp::load(var_30, var_jnt_qposadr, var_32);
        var_31 = wp::copy(var_33);
        // vadr = jnt_dofadr[jntid]                                                           <L 3208>
        var_34 = wp::address(var_jnt_dofadr, var_23);
        var_37 = wp::load(var_34, var_jnt_dofadr, var_36);
        var_35 = wp::copy(var_37);
        // if jnt_typ == JointType.FREE:                                                      <L 3209>
        var_39 = (var_27 == var_38);
        if (var_39) {
            // moment_rownnz_out[worldid, actid] = 6                                          <L 3210>
            wp::array_store(var_moment_rownnz_out, var_0, var_1, var_40);
            // rowadr = wp.atomic_add(moment_nnz, worldid, 6)                                 <L 3211>
            var_42 = wp::atomic_add(var_moment_nnz, var_0, var_41);
            // moment_rowadr_out[worldid, actid] = rowadr                                     <L 3212>
            wp::array_store(var_moment_rowadr_out, var_0, var_1, var_42);
            // moment_colind_out[worldid, rowadr + 0] = vadr + 0                              <L 3213>
            var_44 = wp::add(var_35, var_43);
            var_46 = wp::add(var_42, var_45);
            wp::array_store(var_moment_colind_out, var_0, var_46, var_44);
            // moment_colind_out[worldid, rowadr + 1] = vadr + 1                              <L 3214>
            var_48 = wp::add(var_35, var_47);
            var_50 = wp::add(var_42, var_49);
            wp::array_store(var_moment_colind_out, var_0, var_50, var_48);
            // moment_colind_out[worldid, rowadr + 2] = vadr + 2                              <L 3215>
            var_52 = wp::add(var_35, var_51);
            var_54 = wp::add(var_42, var_53);
            wp::array_store(var_moment_colind_out, var_0, var_54, var_52);
            // moment_colind_out[worldid, rowadr + 3] = vadr + 3                              <L 3216>
            var_56 = wp::add(var_35, var_55);
            var_58 = wp::add(var_42, var_57);
            wp::array_store(var_moment_colind_out, var_0, var_58, var_56);
            // moment_colind_out[worldid, rowadr + 4] = vadr + 4                              <L 3217>
            var_60 = wp::add(var_35, var_59);
            var_62 = wp::add(var_42, var_61);
            wp::array_store(var_moment_colind_out, var_0, var_62, var_60);
            // moment_colind_out[worldid, rowadr + 5] = vadr + 5                              <L 3218>
            var_64 = wp::add(var_35, var_63);
            var_66 = wp::add(var_42, var_65);
            wp::array_store(var_moment_colind_out, var_0, var_66, var_64);
            // actuator_length_out[worldid, actid] = 0.0                                      <L 3219>
            wp::array_store(var_actuator_length_out, var_0, var_1, var_67);
            // if trntype == TrnType.JOINTINPARENT:                                           <L 3220>
            var_69 = (var_3 == var_68);
            if (var_69) {
                // quat = wp.normalize(wp.quat(qpos[qadr + 3], qpos[qadr + 4], qpos[qadr + 5], qpos[qadr + 6]))       <L 3221>
                var_71 = wp::add(var_31, var_70);
                var_72 = wp::address(var_20, var_71);
                var_74 = wp::add(var_31, var_73);
                var_75 = wp::address(var_20, var_74);
                var_77 = wp::add(var_31, var_76);
                var_78 = wp::address(var_20, var_77);
                var_80 = wp::add(var_31, var_79);
                var_81 = wp::address(var_20, var_80);
                var_84 = wp::load(var_72, var_20, var_83);
                var_86 = wp::load(var_75, var_20, var_85);
                var_88 = wp::load(var_78, var_20, var_87);
                var_90 = wp::load(var_81, var_20, var_89);
                var_82 = wp::quat_t<wp::float32>(var_84, var_86, var_88, var_90);
                var_91 = wp::normalize(var_82);
                // quat_neg = math.quat_inv(quat)                                             <L 3222>
                var_92 = quat_inv_0(var_91);
                // gearaxis = math.rot_vec_quat(wp.spatial_bottom(gear), quat_neg)            <L 3223>
                var_93 = wp::spatial_bottom(var_12);
                var_94 = rot_vec_quat_0(var_93, var_92);
                // actuator_moment_out[worldid, rowadr + 0] = gear[0]                         <L 3224>
                var_96 = wp::extract(var_12, var_95);
                var_98 = wp::add(var_42, var_97);
                wp::array_store(var_actuator_moment_out, var_0, var_98, var_96);
                // actuator_moment_out[worldid, rowadr + 1] = gear[1]                         <L 3225>
                var_100 = wp::extract(var_12, var_99);
                var_102 = wp::add(var_42, var_101);
                wp::array_store(var_actuator_moment_out, var_0, var_102, var_100);
                // actuator_moment_out[worldid, rowadr + 2] = gear[2]                         <L 3226>
                var_104 = wp::extract(var_12, var_103);
                var_106 = wp::add(var_42, var_105);
                wp::array_store(var_actuator_moment_out, var_0, var_106, var_104);
                // actuator_moment_out[worldid, rowadr + 3] = gearaxis[0]                     <L 3227>
                var_108 = wp::extract(var_94, var_107);
                var_110 = wp::add(var_42, var_109);
                wp::array_store(var_actuator_moment_out, var_0, var_110, var_108);
                // actuator_moment_out[worldid, rowadr + 4] = gearaxis[1]                     <L 3228>
                var_112 = wp::extract(var_94, var_111);
                var_114 = wp::add(var_42, var_113);
                wp::array_store(var_actuator_moment_out, var_0, var_114, var_112);
                // actuator_moment_out[worldid, rowadr + 5] = gearaxis[2]                     <L 3229>
                var_116 = wp::extract(var_94, var_115);
                var_118 = wp::add(var_42, var_117);
                wp::array_store(var_actuator_moment_out, var_0, var_118, var_116);
            }
            else {
                // actuator_moment_out[worldid, rowadr + 0] = gear[0]                         <L 3231>
                var_120 = wp::extract(var_12, var_119);
                var_122 = wp::add(var_42, var_121);
                wp::array_store(var_actuator_moment_out, var_0, var_122, var_120);
                // actuator_moment_out[worldid, rowadr + 1] = gear[1]                         <L 3232>
                var_124 = wp::extract(var_12, var_123);
                var_126 = wp::add(var_42, var_125);
                wp::array_store(var_actuator_moment_out, var_0, var_126, var_124);
                // actuator_moment_out[worldid, rowadr + 2] = gear[2]                         <L 3233>
                var_128 = wp::extract(var_12, var_127);
                var_130 = wp::add(var_42, var_129);
                wp::array_store(var_actuator_moment_out, var_0, var_130, var_128);
                // actuator_moment_out[worldid, rowadr + 3] = gear[3]                         <L 3234>
                var_132 = wp::extract(var_12, var_131);
                var_134 = wp::add(var_42, var_133);
                wp::array_store(var_actuator_moment_out, var_0, var_134, var_132);
                // actuator_moment_out[worldid, rowadr + 4] = gear[4]                         <L 3235>
                var_136 = wp::extract(var_12, var_135);
                var_138 = wp::add(var_42, var_137);
                wp::array_store(var_actuator_moment_out, var_0, var_138, var_136);
                // actuator_moment_out[worldid, rowadr + 5] = gear[5]                         <L 3236>
                var_140 = wp::extract(var_12, var_139);
                var_142 = wp::add(var_42, var_141);
                wp::array_store(var_actuator_moment_out, var_0, var_142, var_140);
            }
        }
        else {
            // elif jnt_typ == JointType.BALL:                                                <L 3237>
            var_144 = (var_27 == var_143);
            if (var_144) {
                // q = wp.quat(qpos[qadr + 0], qpos[qadr + 1], qpos[qadr + 2], qpos[qadr + 3])       <L 3238>
                var_146 = wp::add(var_31, var_145);
                var_147 = wp::address(var_20, var_146);
                var_149 = wp::add(var_31, var_148);
                var_150 = wp::address(var_20, var_149);
                var_152 = wp::add(var_31, var_151);
                var_153 = wp::address(var_20, var_152);
                var_155 = wp::add(var_31, var_154);
                var_156 = wp::address(var_20, var_155);
                var_159 = wp::load(var_147, var_20, var_158);
                var_161 = wp::load(var_150, var_20, var_160);
                var_163 = wp::load(var_153, var_20, var_162);
                var_165 = wp::load(var_156, var_20, var_164);
                var_157 = wp::quat_t<wp::float32>(var_159, var_161, var_163, var_165);
                // q = wp.normalize(q)                                                        <L 3239>
                var_166 = wp::normalize(var_157);
                // axis_angle = math.quat_to_vel(q)                                           <L 3240>
                var_167 = quat_to_vel_0(var_166);
                // gearaxis = wp.spatial_top(gear)  # [:3]                                    <L 3241>
                var_168 = wp::spatial_top(var_12);
                // if trntype == TrnType.JOINTINPARENT:                                       <L 3242>
                var_170 = (var_3 == var_169);
                if (var_170) {
                    // quat_neg = math.quat_inv(q)                                            <L 3243>
                    var_171 = quat_inv_0(var_166);
                    // gearaxis = math.rot_vec_quat(gearaxis, quat_neg)                       <L 3244>
                    var_172 = rot_vec_quat_0(var_168, var_171);
                }
                var_173 = wp::where(var_170, var_172, var_168);
                // actuator_length_out[worldid, actid] = wp.dot(axis_angle, gearaxis)         <L 3245>
                var_174 = wp::dot(var_167, var_173);
                wp::array_store(var_actuator_length_out, var_0, var_1, var_174);
                // nnz = 3                                                                    <L 3247>
                // moment_rownnz_out[worldid, actid] = nnz                                    <L 3248>
                wp::array_store(var_moment_rownnz_out, var_0, var_1, var_175);
                // rowadr = wp.atomic_add(moment_nnz, worldid, nnz)                           <L 3249>
                var_176 = wp::atomic_add(var_moment_nnz, var_0, var_175);
                // moment_rowadr_out[worldid, actid] = rowadr                                 <L 3250>
                wp::array_store(var_moment_rowadr_out, var_0, var_1, var_176);
                // for i in range(3):                                                         <L 3252>
                // sparseid = rowadr + i                                                      <L 3253>
                var_178 = wp::add(var_176, var_177);
                // moment_colind_out[worldid, sparseid] = vadr + i                            <L 3254>
                var_179 = wp::add(var_35, var_177);
                wp::array_store(var_moment_colind_out, var_0, var_178, var_179);
                // actuator_moment_out[worldid, sparseid] = gearaxis[i]                       <L 3255>
                var_180 = wp::extract(var_173, var_177);
                wp::array_store(var_actuator_moment_out, var_0, var_178, var_180);
                // sparseid = rowadr + i                                                      <L 3253>
                var_182 = wp::add(var_176, var_181);
                // moment_colind_out[worldid, sparseid] = vadr + i                            <L 3254>
                var_183 = wp::add(var_35, var_181);
                wp::array_store(var_moment_colind_out, var_0, var_182, var_183);
                // actuator_moment_out[worldid, sparseid] = gearaxis[i]                       <L 3255>
                var_184 = wp::extract(var_173, var_181);
                wp::array_store(var_actuator_moment_out, var_0, var_182, var_184);
                // sparseid = rowadr + i                                                      <L 3253>
                var_186 = wp::add(var_176, var_185);
                // moment_colind_out[worldid, sparseid] = vadr + i                            <L 3254>
                var_187 = wp::add(var_35, var_185);
                wp::array_store(var_moment_colind_out, var_0, var_186, var_187);
                // actuator_moment_out[worldid, sparseid] = gearaxis[i]                       <L 3255>
                var_188 = wp::extract(var_173, var_185);
                wp::array_store(var_actuator_moment_out, var_0, var_186, var_188);
            }
            else {
                // elif jnt_typ == JointType.SLIDE or jnt_typ == JointType.HINGE:             <L 3256>
                var_191 = (var_27 == var_190);
                var_189 = var_191;
                if (!var_189) {
                    var_193 = (var_27 == var_192);
                    var_189 = var_189 || var_193;
                }
                if (var_189) {
                    // actuator_length_out[worldid, actid] = qpos[qadr] * gear[0]             <L 3257>
                    var_194 = wp::address(var_20, var_31);
                    var_196 = wp::extract(var_12, var_195);
                    var_199 = wp::load(var_194, var_20, var_198);
                    var_197 = wp::mul(var_199, var_196);
                    wp::array_store(var_actuator_length_out, var_0, var_1, var_197);
                    // nnz = 1                                                                <L 3259>
                    // moment_rownnz_out[worldid, actid] = nnz                                <L 3260>
                    wp::array_store(var_moment_rownnz_out, var_0, var_1, var_200);
                    // rowadr = wp.atomic_add(moment_nnz, worldid, nnz)                       <L 3261>
                    var_201 = wp::atomic_add(var_moment_nnz, var_0, var_200);
                    // moment_rowadr_out[worldid, actid] = rowadr                             <L 3262>
                    wp::array_store(var_moment_rowadr_out, var_0, var_1, var_201);
                    // moment_colind_out[worldid, rowadr] = vadr                              <L 3263>
                    wp::array_store(var_moment_colind_out, var_0, var_201, var_35);
                    // actuator_moment_out[worldid, rowadr] = gear[0]                         <L 3264>
                    var_203 = wp::extract(var_12, var_202);
                    wp::array_store(var_actuator_moment_out, var_0, var_201, var_203);
                }
                else {
                    // wp.printf("unrecognized joint type")                                   <L 3266>
                    printf(var_204);
                }
            }
            var_205 = wp::where(var_144, var_175, var_200);
            var_206 = wp::where(var_144, var_176, var_201);
        }
        var_207 = wp::where(var_39, var_42, var_206);
        var_208 = wp::where(var_39, var_92, var_171);
        var_209 = wp::where(var_39, var_94, var_173);
    }
    else {
        // elif trntype == TrnType.SLIDERCRANK:                                               <L 3267>
        var_211 = (var_3 == var_210);
        if (var_211) {
            // trnid = actuator_trnid[actid]                                                  <L 3269>
            var_212 = wp::address(var_actuator_trnid, var_1);
            var_215 = wp::load(var_212, var_actuator_trnid, var_214);
            var_213 = wp::copy(var_215);
            // id = trnid[0]                                                                  <L 3270>
            var_217 = wp::extract(var_213, var_216);
            // idslider = trnid[1]                                                            <L 3271>
            var_219 = wp::extract(var_213, var_218);
            // gear0 = gear[0]                                                                <L 3272>
            var_221 = wp::extract(var_12, var_220);
            // rod = actuator_cranklength[worldid % actuator_cranklength.shape[0], actid]       <L 3273>
            var_222 = &(var_actuator_cranklength.shape);
            var_225 = wp::load(var_222);
            var_224 = wp::extract(var_225, var_223);
            var_226 = wp::mod(var_0, var_224);
            var_227 = wp::address(var_actuator_cranklength, var_226, var_1);
            var_230 = wp::load(var_227, var_actuator_cranklength, var_229);
            var_228 = wp::copy(var_230);
            // site_xmat = site_xmat_in[worldid, idslider]                                    <L 3274>
            var_231 = wp::address(var_site_xmat_in, var_0, var_219);
            var_234 = wp::load(var_231, var_site_xmat_in, var_233);
            var_232 = wp::copy(var_234);
            // axis = wp.vec3(site_xmat[0, 2], site_xmat[1, 2], site_xmat[2, 2])              <L 3275>
            var_237 = wp::extract(var_232, var_235, var_236);
            var_240 = wp::extract(var_232, var_238, var_239);
            var_243 = wp::extract(var_232, var_241, var_242);
            var_244 = wp::vec_t<3, wp::float32>(var_237, var_240, var_243);
            // site_xpos_id = site_xpos_in[worldid, id]                                       <L 3276>
            var_245 = wp::address(var_site_xpos_in, var_0, var_217);
            var_248 = wp::load(var_245, var_site_xpos_in, var_247);
            var_246 = wp::copy(var_248);
            // site_xpos_idslider = site_xpos_in[worldid, idslider]                           <L 3277>
            var_249 = wp::address(var_site_xpos_in, var_0, var_219);
            var_252 = wp::load(var_249, var_site_xpos_in, var_251);
            var_250 = wp::copy(var_252);
            // vec = site_xpos_id - site_xpos_idslider                                        <L 3278>
            var_253 = wp::sub(var_246, var_250);
            // av = wp.dot(vec, axis)                                                         <L 3282>
            var_254 = wp::dot(var_253, var_244);
            // det = av * av + rod * rod - wp.dot(vec, vec)                                   <L 3283>
            var_255 = wp::mul(var_254, var_254);
            var_256 = wp::mul(var_228, var_228);
            var_257 = wp::add(var_255, var_256);
            var_258 = wp::dot(var_253, var_253);
            var_259 = wp::sub(var_257, var_258);
            // ok = 1                                                                         <L 3284>
            // if det <= 0.0:                                                                 <L 3285>
            var_262 = (var_259 <= var_261);
            if (var_262) {
                // ok = 0                                                                     <L 3286>
                // sdet = 0.0                                                                 <L 3287>
                // length = av                                                                <L 3288>
                var_265 = wp::copy(var_254);
            }
            else {
                // sdet = wp.sqrt(det)                                                        <L 3290>
                var_266 = wp::sqrt(var_259);
                // length = av - sdet                                                         <L 3291>
                var_267 = wp::sub(var_254, var_266);
            }
            var_268 = wp::where(var_262, var_263, var_260);
            var_269 = wp::where(var_262, var_264, var_266);
            var_270 = wp::where(var_262, var_265, var_267);
            // actuator_length_out[worldid, actid] = length * gear0                           <L 3293>
            var_271 = wp::mul(var_270, var_221);
            wp::array_store(var_actuator_length_out, var_0, var_1, var_271);
            // if ok == 1:                                                                    <L 3296>
            var_273 = (var_268 == var_272);
            if (var_273) {
                // scale = 1.0 - math.safe_div(av, sdet)                                      <L 3297>
                var_275 = safe_div_0(var_254, var_269);
                var_276 = wp::sub(var_274, var_275);
                // dldv = axis * scale + math.safe_div(vec, sdet)                             <L 3298>
                var_277 = wp::mul(var_244, var_276);
                var_278 = safe_div_0(var_253, var_269);
                var_279 = wp::add(var_277, var_278);
                // dlda = vec * scale                                                         <L 3299>
                var_280 = wp::mul(var_253, var_276);
            }
            else {
                // dldv = axis                                                                <L 3301>
                var_281 = wp::copy(var_244);
                // dlda = vec                                                                 <L 3302>
                var_282 = wp::copy(var_253);
            }
            var_283 = wp::where(var_273, var_279, var_281);
            var_284 = wp::where(var_273, var_280, var_282);
            // b1 = body_weldid[site_bodyid[id]]                                              <L 3305>
            var_285 = wp::address(var_site_bodyid, var_217);
            var_287 = wp::load(var_285, var_site_bodyid, var_286);
            var_288 = wp::address(var_body_weldid, var_287);
            var_291 = wp::load(var_288, var_body_weldid, var_290);
            var_289 = wp::copy(var_291);
            // b2 = body_weldid[site_bodyid[idslider]]                                        <L 3306>
            var_292 = wp::address(var_site_bodyid, var_219);
            var_294 = wp::load(var_292, var_site_bodyid, var_293);
            var_295 = wp::address(var_body_weldid, var_294);
            var_298 = wp::load(var_295, var_body_weldid, var_297);
            var_296 = wp::copy(var_298);
            // da1_init = int(-1)                                                             <L 3307>
            var_300 = wp::int(var_299);
            // da2_init = int(-1)                                                             <L 3308>
            var_302 = wp::int(var_301);
            // if b1 > 0:                                                                     <L 3309>
            var_304 = (var_289 > var_303);
            if (var_304) {
                // da1_init = body_dofadr[b1] + body_dofnum[b1] - 1                           <L 3310>
                var_305 = wp::address(var_body_dofadr, var_289);
                var_306 = wp::address(var_body_dofnum, var_289);
                var_309 = wp::load(var_305, var_body_dofadr, var_308);
                var_311 = wp::load(var_306, var_body_dofnum, var_310);
                var_307 = wp::add(var_309, var_311);
                var_313 = wp::sub(var_307, var_312);
            }
            var_314 = wp::where(var_304, var_313, var_300);
            // if b2 > 0:                                                                     <L 3311>
            var_316 = (var_296 > var_315);
            if (var_316) {
                // da2_init = body_dofadr[b2] + body_dofnum[b2] - 1                           <L 3312>
                var_317 = wp::address(var_body_dofadr, var_296);
                var_318 = wp::address(var_body_dofnum, var_296);
                var_321 = wp::load(var_317, var_body_dofadr, var_320);
                var_323 = wp::load(var_318, var_body_dofnum, var_322);
                var_319 = wp::add(var_321, var_323);
                var_325 = wp::sub(var_319, var_324);
            }
            var_326 = wp::where(var_316, var_325, var_302);
            // da1 = da1_init                                                                 <L 3314>
            var_327 = wp::copy(var_314);
            // da2 = da2_init                                                                 <L 3315>
            var_328 = wp::copy(var_326);
            // ndof = int(0)                                                                  <L 3316>
            var_330 = wp::int(var_329);
            // while da1 >= 0 or da2 >= 0:                                                    <L 3317>
            start_while_0:;
            var_333 = (var_327 >= var_332);
            var_331 = var_333;
            if (!var_331) {
                var_335 = (var_328 >= var_334);
                var_331 = var_331 || var_335;
            }
            if ((var_331) == false) goto end_while_0;
                // da = wp.max(da1, da2)                                                      <L 3318>
                var_336 = wp::max(var_327, var_328);
                // ndof += 1                                                                  <L 3319>
                var_338 = wp::add(var_330, var_337);
                // if da1 == da:                                                              <L 3320>
                var_339 = (var_327 == var_336);
                if (var_339) {
                    // da1 = dof_parentid[da1]                                                <L 3321>
                    var_340 = wp::address(var_dof_parentid, var_327);
                    var_343 = wp::load(var_340, var_dof_parentid, var_342);
                    var_341 = wp::copy(var_343);
                }
                var_344 = wp::where(var_339, var_341, var_327);
                // if da2 == da:                                                              <L 3322>
                var_345 = (var_328 == var_336);
                if (var_345) {
                    // da2 = dof_parentid[da2]                                                <L 3323>
                    var_346 = wp::address(var_dof_parentid, var_328);
                    var_349 = wp::load(var_346, var_dof_parentid, var_348);
                    var_347 = wp::copy(var_349);
                }
                var_350 = wp::where(var_345, var_347, var_328);
                wp::assign(var_327, var_344);
                wp::assign(var_328, var_350);
                wp::assign(var_330, var_338);
    goto start_while_0;
    end_while_0:;
            // moment_rownnz_out[worldid, actid] = ndof                                       <L 3325>
            wp::array_store(var_moment_rownnz_out, var_0, var_1, var_330);
            // rowadr = wp.atomic_add(moment_nnz, worldid, ndof)                              <L 3326>
            var_351 = wp::atomic_add(var_moment_nnz, var_0, var_330);
            // moment_rowadr_out[worldid, actid] = rowadr                                     <L 3327>
            wp::array_store(var_moment_rowadr_out, var_0, var_1, var_351);
            // da1 = da1_init                                                                 <L 3330>
            var_352 = wp::copy(var_314);
            // da2 = da2_init                                                                 <L 3331>
            var_353 = wp::copy(var_326);
            // ptr = ndof - 1                                                                 <L 3333>
            var_355 = wp::sub(var_330, var_354);
            // while da1 >= 0 or da2 >= 0:                                                    <L 3334>
            start_while_2:;
            var_358 = (var_352 >= var_357);
            var_356 = var_358;
            if (!var_356) {
                var_360 = (var_353 >= var_359);
                var_356 = var_356 || var_360;
            }
            if ((var_356) == false) goto end_while_2;
                // da = wp.max(da1, da2)                                                      <L 3335>
                var_361 = wp::max(var_352, var_353);
                // jacp, jacr = support.jac_dof(                                              <L 3338>
                // body_parentid,                                                             <L 3339>
                // body_rootid,                                                               <L 3340>
                // dof_bodyid,                                                                <L 3341>
                // body_isdofancestor,                                                        <L 3342>
                // subtree_com_in,                                                            <L 3343>
                // cdof_in,                                                                   <L 3344>
                // site_xpos_idslider,                                                        <L 3345>
                // site_bodyid[idslider],                                                     <L 3346>
                var_362 = wp::address(var_site_bodyid, var_219);
                // da,                                                                        <L 3347>
                // worldid,                                                                   <L 3348>
                var_366 = wp::load(var_362, var_site_bodyid, var_365);
                jac_dof_0(var_body_parentid, var_body_rootid, var_dof_bodyid, var_body_isdofancestor, var_subtree_com_in, var_cdof_in, var_250, var_366, var_361, var_0, var_363, var_364);
                // jacS = jacp                                                                <L 3350>
                var_367 = wp::copy(var_363);
                // jacA = wp.cross(jacr, axis)                                                <L 3351>
                var_368 = wp::cross(var_364, var_244);
                // jac, _ = support.jac_dof(                                                  <L 3352>
                // body_parentid,                                                             <L 3353>
                // body_rootid,                                                               <L 3354>
                // dof_bodyid,                                                                <L 3355>
                // body_isdofancestor,                                                        <L 3356>
                // subtree_com_in,                                                            <L 3357>
                // cdof_in,                                                                   <L 3358>
                // site_xpos_id,                                                              <L 3359>
                // site_bodyid[id],                                                           <L 3360>
                var_369 = wp::address(var_site_bodyid, var_217);
                // da,                                                                        <L 3361>
                // worldid,                                                                   <L 3362>
                var_373 = wp::load(var_369, var_site_bodyid, var_372);
                jac_dof_0(var_body_parentid, var_body_rootid, var_dof_bodyid, var_body_isdofancestor, var_subtree_com_in, var_cdof_in, var_246, var_373, var_361, var_0, var_370, var_371);
                // jac -= jacS                                                                <L 3364>
                var_374 = wp::sub(var_370, var_367);
                // moment = wp.dot(dlda, jacA) + wp.dot(dldv, jac)                            <L 3367>
                var_375 = wp::dot(var_284, var_368);
                var_376 = wp::dot(var_283, var_374);
                var_377 = wp::add(var_375, var_376);
                // sparseid = rowadr + ptr                                                    <L 3368>
                var_378 = wp::add(var_351, var_355);
                // moment_colind_out[worldid, sparseid] = da                                  <L 3369>
                wp::array_store(var_moment_colind_out, var_0, var_378, var_361);
                // actuator_moment_out[worldid, sparseid] = moment * gear0                    <L 3370>
                var_379 = wp::mul(var_377, var_221);
                wp::array_store(var_actuator_moment_out, var_0, var_378, var_379);
                // ptr -= 1                                                                   <L 3371>
                var_381 = wp::sub(var_355, var_380);
                // if da1 == da:                                                              <L 3373>
                var_382 = (var_352 == var_361);
                if (var_382) {
                    // da1 = dof_parentid[da1]                                                <L 3374>
                    var_383 = wp::address(var_dof_parentid, var_352);
                    var_386 = wp::load(var_383, var_dof_parentid, var_385);
                    var_384 = wp::copy(var_386);
                }
                var_387 = wp::where(var_382, var_384, var_352);
                // if da2 == da:                                                              <L 3375>
                var_388 = (var_353 == var_361);
                if (var_388) {
                    // da2 = dof_parentid[da2]                                                <L 3376>
                    var_389 = wp::address(var_dof_parentid, var_353);
                    var_392 = wp::load(var_389, var_dof_parentid, var_391);
                    var_390 = wp::copy(var_392);
                }
                var_393 = wp::where(var_388, var_390, var_353);
                wp::assign(var_352, var_387);
                wp::assign(var_353, var_393);
                wp::assign(var_336, var_361);
                wp::assign(var_355, var_381);
    goto start_while_2;
    end_while_2:;
        }
        else {
            // elif trntype == TrnType.TENDON:                                                <L 3377>
            var_395 = (var_3 == var_394);
            if (var_395) {
                // tenid = actuator_trnid[actid][0]                                           <L 3378>
                var_396 = wp::address(var_actuator_trnid, var_1);
                var_400 = wp::load(var_396, var_actuator_trnid, var_399);
                var_398 = wp::extract(var_400, var_397);
                // gear0 = gear[0]                                                            <L 3380>
                var_402 = wp::extract(var_12, var_401);
                // actuator_length_out[worldid, actid] = ten_length_in[worldid, tenid] * gear0       <L 3381>
                var_403 = wp::address(var_ten_length_in, var_0, var_398);
                var_406 = wp::load(var_403, var_ten_length_in, var_405);
                var_404 = wp::mul(var_406, var_402);
                wp::array_store(var_actuator_length_out, var_0, var_1, var_404);
                // rownnz_ten = ten_J_rownnz[tenid]                                           <L 3383>
                var_407 = wp::address(var_ten_J_rownnz, var_398);
                var_410 = wp::load(var_407, var_ten_J_rownnz, var_409);
                var_408 = wp::copy(var_410);
                // rowadr_ten = ten_J_rowadr[tenid]                                           <L 3384>
                var_411 = wp::address(var_ten_J_rowadr, var_398);
                var_414 = wp::load(var_411, var_ten_J_rowadr, var_413);
                var_412 = wp::copy(var_414);
                // rowadr_mom = wp.atomic_add(moment_nnz, worldid, rownnz_ten)                <L 3386>
                var_415 = wp::atomic_add(var_moment_nnz, var_0, var_408);
                // moment_rownnz_out[worldid, actid] = rownnz_ten                             <L 3387>
                wp::array_store(var_moment_rownnz_out, var_0, var_1, var_408);
                // moment_rowadr_out[worldid, actid] = rowadr_mom                             <L 3388>
                wp::array_store(var_moment_rowadr_out, var_0, var_1, var_415);
                // for k in range(rownnz_ten):                                                <L 3390>
                var_416 = wp::range(var_408);
                start_for_4:;
                    if (iter_cmp(var_416) == 0) goto end_for_4;
                    var_417 = wp::iter_next(var_416);
                    // sparseid_ten = rowadr_ten + k                                          <L 3391>
                    var_418 = wp::add(var_412, var_417);
                    // sparseid_mom = rowadr_mom + k                                          <L 3392>
                    var_419 = wp::add(var_415, var_417);
                    // moment_colind_out[worldid, sparseid_mom] = ten_J_colind[sparseid_ten]       <L 3393>
                    var_420 = wp::address(var_ten_J_colind, var_418);
                    var_423 = wp::load(var_420, var_ten_J_colind, var_422);
                    var_421 = wp::copy(var_423);
                    wp::array_store(var_moment_colind_out, var_0, var_419, var_421);
                    // actuator_moment_out[worldid, sparseid_mom] = ten_J_in[worldid, sparseid_ten] * gear0       <L 3394>
                    var_424 = wp::address(var_ten_J_in, var_0, var_418);
                    var_427 = wp::load(var_424, var_ten_J_in, var_426);
                    var_425 = wp::mul(var_427, var_402);
                    wp::array_store(var_actuator_moment_out, var_0, var_419, var_425);
                    goto start_for_4;
                end_for_4:;
            }
            else {
                // elif trntype == TrnType.BODY:                                              <L 3395>
                var_429 = (var_3 == var_428);
                if (var_429) {
                    // actuator_length_out[worldid, actid] = 0.0                              <L 3397>
                    wp::array_store(var_actuator_length_out, var_0, var_1, var_430);
                    // rowadr = wp.atomic_add(moment_nnz, worldid, nv)                        <L 3400>
                    var_431 = wp::atomic_add(var_moment_nnz, var_0, var_nv);
                    // moment_rownnz_out[worldid, actid] = nv                                 <L 3401>
                    wp::array_store(var_moment_rownnz_out, var_0, var_1, var_nv);
                    // moment_rowadr_out[worldid, actid] = rowadr                             <L 3402>
                    wp::array_store(var_moment_rowadr_out, var_0, var_1, var_431);
                    // for i in range(nv):                                                    <L 3403>
                    var_432 = wp::range(var_nv);
                    start_for_6:;
                        if (iter_cmp(var_432) == 0) goto end_for_6;
                        var_433 = wp::iter_next(var_432);
                        // sparseid = rowadr + i                                              <L 3404>
                        var_434 = wp::add(var_431, var_433);
                        // moment_colind_out[worldid, sparseid] = i                           <L 3405>
                        wp::array_store(var_moment_colind_out, var_0, var_434, var_433);
                        // actuator_moment_out[worldid, sparseid] = 0.0                       <L 3406>
                        wp::array_store(var_actuator_moment_out, var_0, var_434, var_435);
                        goto start_for_6;
                    end_for_6:;
                }
                else {
                    // elif trntype == TrnType.SITE:                                          <L 3409>
                    var_437 = (var_3 == var_436);
                    if (var_437) {
                        // trnid = actuator_trnid[actid]                                      <L 3410>
                        var_438 = wp::address(var_actuator_trnid, var_1);
                        var_441 = wp::load(var_438, var_actuator_trnid, var_440);
                        var_439 = wp::copy(var_441);
                        // siteid = trnid[0]                                                  <L 3411>
                        var_443 = wp::extract(var_439, var_442);
                        // refid = trnid[1]                                                   <L 3412>
                        var_445 = wp::extract(var_439, var_444);
                        // gear = actuator_gear[actuator_gear_id, actid]                      <L 3414>
                        var_446 = wp::address(var_actuator_gear, var_10, var_1);
                        var_449 = wp::load(var_446, var_actuator_gear, var_448);
                        var_447 = wp::copy(var_449);
                        // site_quat_id = worldid % site_quat.shape[0]                        <L 3415>
                        var_450 = &(var_site_quat.shape);
                        var_453 = wp::load(var_450);
                        var_452 = wp::extract(var_453, var_451);
                        var_454 = wp::mod(var_0, var_452);
                        // gear_translation = wp.spatial_top(gear)                            <L 3416>
                        var_455 = wp::spatial_top(var_447);
                        // gear_rotational = wp.spatial_bottom(gear)                          <L 3417>
                        var_456 = wp::spatial_bottom(var_447);
                        // if refid == -1:                                                    <L 3420>
                        var_458 = (var_445 == var_457);
                        if (var_458) {
                            // site_xmat = site_xmat_in[worldid, siteid]                      <L 3422>
                            var_459 = wp::address(var_site_xmat_in, var_0, var_443);
                            var_462 = wp::load(var_459, var_site_xmat_in, var_461);
                            var_460 = wp::copy(var_462);
                            // wrench_translation = site_xmat @ gear_translation              <L 3423>
                            var_463 = wp::mul(var_460, var_455);
                            // wrench_rotation = site_xmat @ gear_rotational                  <L 3424>
                            var_464 = wp::mul(var_460, var_456);
                            // b1 = body_weldid[site_bodyid[siteid]]                          <L 3427>
                            var_465 = wp::address(var_site_bodyid, var_443);
                            var_467 = wp::load(var_465, var_site_bodyid, var_466);
                            var_468 = wp::address(var_body_weldid, var_467);
                            var_471 = wp::load(var_468, var_body_weldid, var_470);
                            var_469 = wp::copy(var_471);
                            // da_init = int(-1)                                              <L 3428>
                            var_473 = wp::int(var_472);
                            // if b1 > 0:                                                     <L 3429>
                            var_475 = (var_469 > var_474);
                            if (var_475) {
                                // da_init = body_dofadr[b1] + body_dofnum[b1] - 1            <L 3430>
                                var_476 = wp::address(var_body_dofadr, var_469);
                                var_477 = wp::address(var_body_dofnum, var_469);
                                var_480 = wp::load(var_476, var_body_dofadr, var_479);
                                var_482 = wp::load(var_477, var_body_dofnum, var_481);
                                var_478 = wp::add(var_480, var_482);
                                var_484 = wp::sub(var_478, var_483);
                            }
                            var_485 = wp::where(var_475, var_484, var_473);
                            // da = da_init                                                   <L 3432>
                            var_486 = wp::copy(var_485);
                            // ndof = int(0)                                                  <L 3433>
                            var_488 = wp::int(var_487);
                            // while da >= 0:                                                 <L 3434>
                            start_while_8:;
                            var_490 = (var_486 >= var_489);
                            if ((var_490) == false) goto end_while_8;
                                // ndof += 1                                                  <L 3435>
                                var_492 = wp::add(var_488, var_491);
                                // da = dof_parentid[da]                                      <L 3436>
                                var_493 = wp::address(var_dof_parentid, var_486);
                                var_496 = wp::load(var_493, var_dof_parentid, var_495);
                                var_494 = wp::copy(var_496);
                                wp::assign(var_486, var_494);
                                wp::assign(var_488, var_492);
    goto start_while_8;
    end_while_8:;
                            // moment_rownnz_out[worldid, actid] = ndof                       <L 3438>
                            wp::array_store(var_moment_rownnz_out, var_0, var_1, var_488);
                            // rowadr = wp.atomic_add(moment_nnz, worldid, ndof)              <L 3439>
                            var_497 = wp::atomic_add(var_moment_nnz, var_0, var_488);
                            // moment_rowadr_out[worldid, actid] = rowadr                     <L 3440>
                            wp::array_store(var_moment_rowadr_out, var_0, var_1, var_497);
                            // actuator_length_out[worldid, actid] = 0.0                      <L 3441>
                            wp::array_store(var_actuator_length_out, var_0, var_1, var_498);
                            // da = da_init                                                   <L 3444>
                            var_499 = wp::copy(var_485);
                            // ptr = ndof - 1                                                 <L 3445>
                            var_501 = wp::sub(var_488, var_500);
                            // while da >= 0:                                                 <L 3446>
                            start_while_10:;
                            var_503 = (var_499 >= var_502);
                            if ((var_503) == false) goto end_while_10;
                                // jacp, jacr = support.jac_dof(                              <L 3447>
                                // body_parentid,                                             <L 3448>
                                // body_rootid,                                               <L 3449>
                                // dof_bodyid,                                                <L 3450>
                                // body_isdofancestor,                                        <L 3451>
                                // subtree_com_in,                                            <L 3452>
                                // cdof_in,                                                   <L 3453>
                                // site_xpos_in[worldid, siteid],                             <L 3454>
                                var_504 = wp::address(var_site_xpos_in, var_0, var_443);
                                // site_bodyid[siteid],                                       <L 3455>
                                var_505 = wp::address(var_site_bodyid, var_443);
                                // da,                                                        <L 3456>
                                // worldid,                                                   <L 3457>
                                var_509 = wp::load(var_504, var_site_xpos_in, var_508);
                                var_511 = wp::load(var_505, var_site_bodyid, var_510);
                                jac_dof_0(var_body_parentid, var_body_rootid, var_dof_bodyid, var_body_isdofancestor, var_subtree_com_in, var_cdof_in, var_509, var_511, var_499, var_0, var_506, var_507);
                                // moment = wp.dot(jacp, wrench_translation) + wp.dot(jacr, wrench_rotation)       <L 3459>
                                var_512 = wp::dot(var_506, var_463);
                                var_513 = wp::dot(var_507, var_464);
                                var_514 = wp::add(var_512, var_513);
                                // sparseid = rowadr + ptr                                    <L 3460>
                                var_515 = wp::add(var_497, var_501);
                                // moment_colind_out[worldid, sparseid] = da                  <L 3461>
                                wp::array_store(var_moment_colind_out, var_0, var_515, var_499);
                                // actuator_moment_out[worldid, sparseid] = moment            <L 3462>
                                wp::array_store(var_actuator_moment_out, var_0, var_515, var_514);
                                // ptr -= 1                                                   <L 3463>
                                var_517 = wp::sub(var_501, var_516);
                                // da = dof_parentid[da]                                      <L 3464>
                                var_518 = wp::address(var_dof_parentid, var_499);
                                var_521 = wp::load(var_518, var_dof_parentid, var_520);
                                var_519 = wp::copy(var_521);
                                wp::assign(var_499, var_519);
                                wp::assign(var_501, var_517);
    goto start_while_10;
    end_while_10:;
                        }
                        else {
                            // bodyid = site_bodyid[siteid]                                   <L 3468>
                            var_522 = wp::address(var_site_bodyid, var_443);
                            var_525 = wp::load(var_522, var_site_bodyid, var_524);
                            var_523 = wp::copy(var_525);
                            // bodyrefid = site_bodyid[refid]                                 <L 3469>
                            var_526 = wp::address(var_site_bodyid, var_445);
                            var_529 = wp::load(var_526, var_site_bodyid, var_528);
                            var_527 = wp::copy(var_529);
                            // b0 = body_weldid[bodyid]                                       <L 3470>
                            var_530 = wp::address(var_body_weldid, var_523);
                            var_533 = wp::load(var_530, var_body_weldid, var_532);
                            var_531 = wp::copy(var_533);
                            // b1 = body_weldid[bodyrefid]                                    <L 3471>
                            var_534 = wp::address(var_body_weldid, var_527);
                            var_537 = wp::load(var_534, var_body_weldid, var_536);
                            var_535 = wp::copy(var_537);
                            // dofadr0 = body_dofadr[b0] + body_dofnum[b0] - 1                <L 3472>
                            var_538 = wp::address(var_body_dofadr, var_531);
                            var_539 = wp::address(var_body_dofnum, var_531);
                            var_542 = wp::load(var_538, var_body_dofadr, var_541);
                            var_544 = wp::load(var_539, var_body_dofnum, var_543);
                            var_540 = wp::add(var_542, var_544);
                            var_546 = wp::sub(var_540, var_545);
                            // dofadr1 = body_dofadr[b1] + body_dofnum[b1] - 1                <L 3473>
                            var_547 = wp::address(var_body_dofadr, var_535);
                            var_548 = wp::address(var_body_dofnum, var_535);
                            var_551 = wp::load(var_547, var_body_dofadr, var_550);
                            var_553 = wp::load(var_548, var_body_dofnum, var_552);
                            var_549 = wp::add(var_551, var_553);
                            var_555 = wp::sub(var_549, var_554);
                            // dofadr_common = -1                                             <L 3476>
                            // if dofadr0 >= 0 and dofadr1 >= 0:                              <L 3477>
                            var_559 = (var_546 >= var_558);
                            var_557 = var_559;
                            if (var_557) {
                                var_561 = (var_555 >= var_560);
                                var_557 = var_557 && var_561;
                            }
                            if (var_557) {
                                // while dofadr0 != dofadr1:                                  <L 3479>
                                start_while_12:;
                                var_562 = (var_546 != var_555);
                                if ((var_562) == false) goto end_while_12;
                                    // if dofadr0 < dofadr1:                                  <L 3480>
                                    var_563 = (var_546 < var_555);
                                    if (var_563) {
                                        // dofadr1 = dof_parentid[dofadr1]                    <L 3481>
                                        var_564 = wp::address(var_dof_parentid, var_555);
                                        var_567 = wp::load(var_564, var_dof_parentid, var_566);
                                        var_565 = wp::copy(var_567);
                                    }
                                    else {
                                        // dofadr0 = dof_parentid[dofadr0]                    <L 3483>
                                        var_568 = wp::address(var_dof_parentid, var_546);
                                        var_571 = wp::load(var_568, var_dof_parentid, var_570);
                                        var_569 = wp::copy(var_571);
                                    }
                                    var_572 = wp::where(var_563, var_546, var_569);
                                    var_573 = wp::where(var_563, var_565, var_555);
                                    // if dofadr0 == -1 or dofadr1 == -1:                     <L 3485>
                                    var_576 = (var_572 == var_575);
                                    var_574 = var_576;
                                    if (!var_574) {
                                        var_578 = (var_573 == var_577);
                                        var_574 = var_574 || var_578;
                                    }
                                    if (var_574) {
                                        // break                                              <L 3487>
                                        wp::assign(var_546, var_572);
                                        wp::assign(var_555, var_573);
                                        goto end_while_12;
                                    }
                                    var_579 = wp::where(var_574, var_546, var_572);
                                    var_580 = wp::where(var_574, var_555, var_573);
                                    wp::assign(var_546, var_579);
                                    wp::assign(var_555, var_580);
    goto start_while_12;
    end_while_12:;
                                // if dofadr0 == dofadr1:                                     <L 3490>
                                var_581 = (var_546 == var_555);
                                if (var_581) {
                                    // dofadr_common = dofadr0                                <L 3491>
                                    var_582 = wp::copy(var_546);
                                }
                                var_583 = wp::where(var_581, var_582, var_556);
                            }
                            var_584 = wp::where(var_557, var_583, var_556);
                            // translational_transmission = not (gear[0] == 0.0 and gear[1] == 0.0 and gear[2] == 0.0)       <L 3493>
                            var_587 = wp::extract(var_447, var_586);
                            var_589 = (var_587 == var_588);
                            var_585 = var_589;
                            if (var_585) {
                                var_591 = wp::extract(var_447, var_590);
                                var_593 = (var_591 == var_592);
                                var_585 = var_585 && var_593;
                            }
                            if (var_585) {
                                var_595 = wp::extract(var_447, var_594);
                                var_597 = (var_595 == var_596);
                                var_585 = var_585 && var_597;
                            }
                            var_598 = wp::unot(var_585);
                            // rotational_transmission = not (gear[3] == 0.0 and gear[4] == 0.0 and gear[5] == 0.0)       <L 3494>
                            var_601 = wp::extract(var_447, var_600);
                            var_603 = (var_601 == var_602);
                            var_599 = var_603;
                            if (var_599) {
                                var_605 = wp::extract(var_447, var_604);
                                var_607 = (var_605 == var_606);
                                var_599 = var_599 && var_607;
                            }
                            if (var_599) {
                                var_609 = wp::extract(var_447, var_608);
                                var_611 = (var_609 == var_610);
                                var_599 = var_599 && var_611;
                            }
                            var_612 = wp::unot(var_599);
                            // site_xpos = site_xpos_in[worldid, siteid]                      <L 3496>
                            var_613 = wp::address(var_site_xpos_in, var_0, var_443);
                            var_616 = wp::load(var_613, var_site_xpos_in, var_615);
                            var_614 = wp::copy(var_616);
                            // ref_xpos = site_xpos_in[worldid, refid]                        <L 3497>
                            var_617 = wp::address(var_site_xpos_in, var_0, var_445);
                            var_620 = wp::load(var_617, var_site_xpos_in, var_619);
                            var_618 = wp::copy(var_620);
                            // ref_xmat = site_xmat_in[worldid, refid]                        <L 3498>
                            var_621 = wp::address(var_site_xmat_in, var_0, var_445);
                            var_624 = wp::load(var_621, var_site_xmat_in, var_623);
                            var_622 = wp::copy(var_624);
                            // length = float(0.0)                                            <L 3500>
                            var_626 = wp::float(var_625);
                            // if translational_transmission:                                 <L 3502>
                            var_627 = wp::copy(var_598);
                            if (var_627) {
                                // vec = wp.transpose(ref_xmat) @ (site_xpos - ref_xpos)       <L 3504>
                                var_628 = wp::transpose(var_622);
                                var_629 = wp::sub(var_614, var_618);
                                var_630 = wp::mul(var_628, var_629);
                                // length += wp.dot(vec, gear_translation)                    <L 3505>
                                var_631 = wp::dot(var_630, var_455);
                                var_632 = wp::add(var_626, var_631);
                                // wrench_translation = ref_xmat @ gear_translation           <L 3507>
                                var_633 = wp::mul(var_622, var_455);
                            }
                            var_634 = wp::where(var_627, var_632, var_626);
                            // if rotational_transmission:                                    <L 3509>
                            var_635 = wp::copy(var_612);
                            if (var_635) {
                                // quat = math.mul_quat(xquat_in[worldid, bodyid], site_quat[site_quat_id, siteid])       <L 3511>
                                var_636 = wp::address(var_xquat_in, var_0, var_523);
                                var_637 = wp::address(var_site_quat, var_454, var_443);
                                var_640 = wp::load(var_636, var_xquat_in, var_639);
                                var_642 = wp::load(var_637, var_site_quat, var_641);
                                var_638 = mul_quat_0(var_640, var_642);
                                // refquat = math.mul_quat(xquat_in[worldid, bodyrefid], site_quat[site_quat_id, refid])       <L 3512>
                                var_643 = wp::address(var_xquat_in, var_0, var_527);
                                var_644 = wp::address(var_site_quat, var_454, var_445);
                                var_647 = wp::load(var_643, var_xquat_in, var_646);
                                var_649 = wp::load(var_644, var_site_quat, var_648);
                                var_645 = mul_quat_0(var_647, var_649);
                                // vec = math.quat_sub(quat, refquat)                         <L 3515>
                                var_650 = quat_sub_0(var_638, var_645);
                                // length += wp.dot(vec, gear_rotational)                     <L 3516>
                                var_651 = wp::dot(var_650, var_456);
                                var_652 = wp::add(var_634, var_651);
                                // wrench_rotation = ref_xmat @ gear_rotational               <L 3518>
                                var_653 = wp::mul(var_622, var_456);
                            }
                            var_654 = wp::where(var_635, var_652, var_634);
                            var_655 = wp::where(var_635, var_650, var_630);
                            // actuator_length_out[worldid, actid] = length                   <L 3520>
                            wp::array_store(var_actuator_length_out, var_0, var_1, var_654);
                            // da1_init = int(-1)                                             <L 3523>
                            var_657 = wp::int(var_656);
                            // da2_init = int(-1)                                             <L 3524>
                            var_659 = wp::int(var_658);
                            // if b0 > 0:                                                     <L 3525>
                            var_661 = (var_531 > var_660);
                            if (var_661) {
                                // da1_init = body_dofadr[b0] + body_dofnum[b0] - 1           <L 3526>
                                var_662 = wp::address(var_body_dofadr, var_531);
                                var_663 = wp::address(var_body_dofnum, var_531);
                                var_666 = wp::load(var_662, var_body_dofadr, var_665);
                                var_668 = wp::load(var_663, var_body_dofnum, var_667);
                                var_664 = wp::add(var_666, var_668);
                                var_670 = wp::sub(var_664, var_669);
                            }
                            var_671 = wp::where(var_661, var_670, var_657);
                            // if b1 > 0:                                                     <L 3527>
                            var_673 = (var_535 > var_672);
                            if (var_673) {
                                // da2_init = body_dofadr[b1] + body_dofnum[b1] - 1           <L 3528>
                                var_674 = wp::address(var_body_dofadr, var_535);
                                var_675 = wp::address(var_body_dofnum, var_535);
                                var_678 = wp::load(var_674, var_body_dofadr, var_677);
                                var_680 = wp::load(var_675, var_body_dofnum, var_679);
                                var_676 = wp::add(var_678, var_680);
                                var_682 = wp::sub(var_676, var_681);
                            }
                            var_683 = wp::where(var_673, var_682, var_659);
                            // da1 = da1_init                                                 <L 3530>
                            var_684 = wp::copy(var_671);
                            // da2 = da2_init                                                 <L 3531>
                            var_685 = wp::copy(var_683);
                            // ndof = int(0)                                                  <L 3532>
                            var_687 = wp::int(var_686);
                            // while da1 >= 0 or da2 >= 0:                                    <L 3533>
                            start_while_14:;
                            var_690 = (var_684 >= var_689);
                            var_688 = var_690;
                            if (!var_688) {
                                var_692 = (var_685 >= var_691);
                                var_688 = var_688 || var_692;
                            }
                            if ((var_688) == false) goto end_while_14;
                                // da = wp.max(da1, da2)                                      <L 3534>
                                var_693 = wp::max(var_684, var_685);
                                // if da1 == da and da2 == da:                                <L 3535>
                                var_695 = (var_684 == var_693);
                                var_694 = var_695;
                                if (var_694) {
                                    var_696 = (var_685 == var_693);
                                    var_694 = var_694 && var_696;
                                }
                                if (var_694) {
                                    // break                                                  <L 3536>
                                    goto end_while_14;
                                }
                                // ndof += 1                                                  <L 3537>
                                var_698 = wp::add(var_687, var_697);
                                // if da1 == da:                                              <L 3538>
                                var_699 = (var_684 == var_693);
                                if (var_699) {
                                    // da1 = dof_parentid[da1]                                <L 3539>
                                    var_700 = wp::address(var_dof_parentid, var_684);
                                    var_703 = wp::load(var_700, var_dof_parentid, var_702);
                                    var_701 = wp::copy(var_703);
                                }
                                var_704 = wp::where(var_699, var_701, var_684);
                                // if da2 == da:                                              <L 3540>
                                var_705 = (var_685 == var_693);
                                if (var_705) {
                                    // da2 = dof_parentid[da2]                                <L 3541>
                                    var_706 = wp::address(var_dof_parentid, var_685);
                                    var_709 = wp::load(var_706, var_dof_parentid, var_708);
                                    var_707 = wp::copy(var_709);
                                }
                                var_710 = wp::where(var_705, var_707, var_685);
                                wp::assign(var_684, var_704);
                                wp::assign(var_685, var_710);
                                wp::assign(var_687, var_698);
    goto start_while_14;
    end_while_14:;
                            // moment_rownnz_out[worldid, actid] = ndof                       <L 3543>
                            wp::array_store(var_moment_rownnz_out, var_0, var_1, var_687);
                            // rowadr = wp.atomic_add(moment_nnz, worldid, ndof)              <L 3544>
                            var_711 = wp::atomic_add(var_moment_nnz, var_0, var_687);
                            // moment_rowadr_out[worldid, actid] = rowadr                     <L 3545>
                            wp::array_store(var_moment_rowadr_out, var_0, var_1, var_711);
                            // da1 = da1_init                                                 <L 3548>
                            var_712 = wp::copy(var_671);
                            // da2 = da2_init                                                 <L 3549>
                            var_713 = wp::copy(var_683);
                            // ptr = ndof - 1                                                 <L 3551>
                            var_715 = wp::sub(var_687, var_714);
                            // while da1 >= 0 or da2 >= 0:                                    <L 3552>
                            start_while_16:;
                            var_718 = (var_712 >= var_717);
                            var_716 = var_718;
                            if (!var_716) {
                                var_720 = (var_713 >= var_719);
                                var_716 = var_716 || var_720;
                            }
                            if ((var_716) == false) goto end_while_16;
                                // da = wp.max(da1, da2)                                      <L 3553>
                                var_721 = wp::max(var_712, var_713);
                                // if da1 == da and da2 == da:                                <L 3554>
                                var_723 = (var_712 == var_721);
                                var_722 = var_723;
                                if (var_722) {
                                    var_724 = (var_713 == var_721);
                                    var_722 = var_722 && var_724;
                                }
                                if (var_722) {
                                    // break                                                  <L 3555>
                                    wp::assign(var_693, var_721);
                                    goto end_while_16;
                                }
                                var_725 = wp::where(var_722, var_693, var_721);
                                // jacp, jacr = support.jac_dof(                              <L 3557>
                                // body_parentid,                                             <L 3558>
                                // body_rootid,                                               <L 3559>
                                // dof_bodyid,                                                <L 3560>
                                // body_isdofancestor,                                        <L 3561>
                                // subtree_com_in,                                            <L 3562>
                                // cdof_in,                                                   <L 3563>
                                // site_xpos,                                                 <L 3564>
                                // site_bodyid[siteid],                                       <L 3565>
                                var_726 = wp::address(var_site_bodyid, var_443);
                                // da,                                                        <L 3566>
                                // worldid,                                                   <L 3567>
                                var_730 = wp::load(var_726, var_site_bodyid, var_729);
                                jac_dof_0(var_body_parentid, var_body_rootid, var_dof_bodyid, var_body_isdofancestor, var_subtree_com_in, var_cdof_in, var_614, var_730, var_725, var_0, var_727, var_728);
                                // jacpref, jacrref = support.jac_dof(                        <L 3569>
                                // body_parentid,                                             <L 3570>
                                // body_rootid,                                               <L 3571>
                                // dof_bodyid,                                                <L 3572>
                                // body_isdofancestor,                                        <L 3573>
                                // subtree_com_in,                                            <L 3574>
                                // cdof_in,                                                   <L 3575>
                                // ref_xpos,                                                  <L 3576>
                                // site_bodyid[refid],                                        <L 3577>
                                var_731 = wp::address(var_site_bodyid, var_445);
                                // da,                                                        <L 3578>
                                // worldid,                                                   <L 3579>
                                var_735 = wp::load(var_731, var_site_bodyid, var_734);
                                jac_dof_0(var_body_parentid, var_body_rootid, var_dof_bodyid, var_body_isdofancestor, var_subtree_com_in, var_cdof_in, var_618, var_735, var_725, var_0, var_732, var_733);
                                // moment = float(0.0)                                        <L 3582>
                                var_737 = wp::float(var_736);
                                // if translational_transmission:                             <L 3583>
                                var_738 = wp::copy(var_598);
                                if (var_738) {
                                    // moment += wp.dot(jacp - jacpref, wrench_translation)       <L 3584>
                                    var_739 = wp::sub(var_727, var_732);
                                    var_740 = wp::dot(var_739, var_633);
                                    var_741 = wp::add(var_737, var_740);
                                }
                                var_742 = wp::where(var_738, var_741, var_737);
                                // if rotational_transmission:                                <L 3585>
                                var_743 = wp::copy(var_612);
                                if (var_743) {
                                    // moment += wp.dot(jacr - jacrref, wrench_rotation)       <L 3586>
                                    var_744 = wp::sub(var_728, var_733);
                                    var_745 = wp::dot(var_744, var_653);
                                    var_746 = wp::add(var_742, var_745);
                                }
                                var_747 = wp::where(var_743, var_746, var_742);
                                // sparseid = rowadr + ptr                                    <L 3588>
                                var_748 = wp::add(var_711, var_715);
                                // moment_colind_out[worldid, sparseid] = da                  <L 3589>
                                wp::array_store(var_moment_colind_out, var_0, var_748, var_725);
                                // actuator_moment_out[worldid, sparseid] = moment            <L 3590>
                                wp::array_store(var_actuator_moment_out, var_0, var_748, var_747);
                                // ptr -= 1                                                   <L 3591>
                                var_750 = wp::sub(var_715, var_749);
                                // if da1 == da:                                              <L 3593>
                                var_751 = (var_712 == var_725);
                                if (var_751) {
                                    // da1 = dof_parentid[da1]                                <L 3594>
                                    var_752 = wp::address(var_dof_parentid, var_712);
                                    var_755 = wp::load(var_752, var_dof_parentid, var_754);
                                    var_753 = wp::copy(var_755);
                                }
                                var_756 = wp::where(var_751, var_753, var_712);
                                // if da2 == da:                                              <L 3595>
                                var_757 = (var_713 == var_725);
                                if (var_757) {
                                    // da2 = dof_parentid[da2]                                <L 3596>
                                    var_758 = wp::address(var_dof_parentid, var_713);
                                    var_761 = wp::load(var_758, var_dof_parentid, var_760);
                                    var_759 = wp::copy(var_761);
                                }
                                var_762 = wp::where(var_757, var_759, var_713);
                                wp::assign(var_712, var_756);
                                wp::assign(var_713, var_762);
                                wp::assign(var_693, var_725);
                                wp::assign(var_715, var_750);
    goto start_while_16;
    end_while_16:;
                        }
                        var_763 = wp::where(var_458, var_463, var_633);
                        var_764 = wp::where(var_458, var_464, var_653);
                        var_765 = wp::where(var_458, var_469, var_535);
                        var_766 = wp::where(var_458, var_499, var_693);
                        var_767 = wp::where(var_458, var_488, var_687);
                        var_768 = wp::where(var_458, var_497, var_711);
                        var_769 = wp::where(var_458, var_501, var_715);
                        var_770 = wp::where(var_458, var_506, var_727);
                        var_771 = wp::where(var_458, var_507, var_728);
                        var_772 = wp::where(var_458, var_514, var_747);
                        var_773 = wp::where(var_458, var_515, var_748);
                    }
                    else {
                        // wp.printf("unhandled transmission type %d\n", trntype)             <L 3598>
                        printf(var_774, var_3);
                    }
                    var_775 = wp::where(var_437, var_447, var_12);
                }
                var_776 = wp::where(var_429, var_12, var_775);
                var_777 = wp::where(var_429, var_431, var_768);
                var_778 = wp::where(var_429, var_434, var_773);
            }
            var_779 = wp::where(var_395, var_12, var_776);
        }
        var_780 = wp::where(var_211, var_12, var_779);
        var_781 = wp::where(var_211, var_213, var_439);
        var_782 = wp::where(var_211, var_221, var_402);
        var_783 = wp::where(var_211, var_232, var_460);
        var_784 = wp::where(var_211, var_253, var_655);
        var_785 = wp::where(var_211, var_270, var_654);
        var_786 = wp::where(var_211, var_289, var_765);
        var_787 = wp::where(var_211, var_314, var_671);
        var_788 = wp::where(var_211, var_326, var_683);
        var_789 = wp::where(var_211, var_352, var_712);
        var_790 = wp::where(var_211, var_353, var_713);
        var_791 = wp::where(var_211, var_330, var_767);
        var_792 = wp::where(var_211, var_336, var_766);
        var_793 = wp::where(var_211, var_351, var_777);
        var_794 = wp::where(var_211, var_355, var_769);
        var_795 = wp::where(var_211, var_363, var_770);
        var_796 = wp::where(var_211, var_364, var_771);
        var_797 = wp::where(var_211, var_377, var_772);
        var_798 = wp::where(var_211, var_378, var_778);
    }
    var_799 = wp::where(var_15, var_12, var_780);
    var_800 = wp::where(var_15, var_207, var_793);
    var_801 = wp::where(var_15, var_91, var_638);
    var_802 = wp::where(var_15, var_185, var_433);
    var_803 = wp::where(var_15, var_186, var_798);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _transmission__locals__kernel_380248c8_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__transmission__locals__kernel_380248c8 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _transmission__locals__kernel_380248c8_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _transmission__locals__kernel_380248c8_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _transmission__locals__kernel_380248c8_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__transmission__locals__kernel_380248c8 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _transmission__locals__kernel_380248c8_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _transmission__locals__kernel_380248c8_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__transmission__locals__kernel_380248c8 *_wp_args)
{
    _transmission__locals__kernel_380248c8_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


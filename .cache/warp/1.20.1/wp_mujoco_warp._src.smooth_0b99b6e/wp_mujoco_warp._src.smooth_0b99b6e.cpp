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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:59
static wp::mat_t<3, 3, wp::float32> quat_to_mat_0(
    wp::quat_t<wp::float32> var_quat)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 0;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 0;
    wp::float32 var_6;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    wp::float32 var_9;
    const wp::int32 var_10 = 0;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 0;
    wp::float32 var_16;
    const wp::int32 var_17 = 3;
    wp::float32 var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 1;
    wp::float32 var_21;
    const wp::int32 var_22 = 1;
    wp::float32 var_23;
    wp::float32 var_24;
    const wp::int32 var_25 = 1;
    wp::float32 var_26;
    const wp::int32 var_27 = 2;
    wp::float32 var_28;
    wp::float32 var_29;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    const wp::int32 var_32 = 3;
    wp::float32 var_33;
    wp::float32 var_34;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    const wp::int32 var_37 = 2;
    wp::float32 var_38;
    wp::float32 var_39;
    const wp::int32 var_40 = 2;
    wp::float32 var_41;
    const wp::int32 var_42 = 3;
    wp::float32 var_43;
    wp::float32 var_44;
    const wp::int32 var_45 = 3;
    wp::float32 var_46;
    const wp::int32 var_47 = 3;
    wp::float32 var_48;
    wp::float32 var_49;
    wp::float32 var_50;
    wp::float32 var_51;
    wp::float32 var_52;
    const wp::float32 var_53 = 2.0;
    wp::float32 var_54;
    wp::float32 var_55;
    const wp::float32 var_56 = 2.0;
    wp::float32 var_57;
    wp::float32 var_58;
    const wp::float32 var_59 = 2.0;
    wp::float32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    const wp::float32 var_65 = 2.0;
    wp::float32 var_66;
    wp::float32 var_67;
    const wp::float32 var_68 = 2.0;
    wp::float32 var_69;
    wp::float32 var_70;
    const wp::float32 var_71 = 2.0;
    wp::float32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    wp::mat_t<3, 3, wp::float32> var_77;
    //---------
    // forward
    // def quat_to_mat(quat: wp.quat) -> wp.mat33:                                            <L 60>
    // q00 = quat[0] * quat[0]                                                                <L 62>
    var_1 = wp::extract(var_quat, var_0);
    var_3 = wp::extract(var_quat, var_2);
    var_4 = wp::mul(var_1, var_3);
    // q01 = quat[0] * quat[1]                                                                <L 63>
    var_6 = wp::extract(var_quat, var_5);
    var_8 = wp::extract(var_quat, var_7);
    var_9 = wp::mul(var_6, var_8);
    // q02 = quat[0] * quat[2]                                                                <L 64>
    var_11 = wp::extract(var_quat, var_10);
    var_13 = wp::extract(var_quat, var_12);
    var_14 = wp::mul(var_11, var_13);
    // q03 = quat[0] * quat[3]                                                                <L 65>
    var_16 = wp::extract(var_quat, var_15);
    var_18 = wp::extract(var_quat, var_17);
    var_19 = wp::mul(var_16, var_18);
    // q11 = quat[1] * quat[1]                                                                <L 66>
    var_21 = wp::extract(var_quat, var_20);
    var_23 = wp::extract(var_quat, var_22);
    var_24 = wp::mul(var_21, var_23);
    // q12 = quat[1] * quat[2]                                                                <L 67>
    var_26 = wp::extract(var_quat, var_25);
    var_28 = wp::extract(var_quat, var_27);
    var_29 = wp::mul(var_26, var_28);
    // q13 = quat[1] * quat[3]                                                                <L 68>
    var_31 = wp::extract(var_quat, var_30);
    var_33 = wp::extract(var_quat, var_32);
    var_34 = wp::mul(var_31, var_33);
    // q22 = quat[2] * quat[2]                                                                <L 69>
    var_36 = wp::extract(var_quat, var_35);
    var_38 = wp::extract(var_quat, var_37);
    var_39 = wp::mul(var_36, var_38);
    // q23 = quat[2] * quat[3]                                                                <L 70>
    var_41 = wp::extract(var_quat, var_40);
    var_43 = wp::extract(var_quat, var_42);
    var_44 = wp::mul(var_41, var_43);
    // q33 = quat[3] * quat[3]                                                                <L 71>
    var_46 = wp::extract(var_quat, var_45);
    var_48 = wp::extract(var_quat, var_47);
    var_49 = wp::mul(var_46, var_48);
    // return wp.mat33(                                                                       <L 73>
    // q00 + q11 - q22 - q33,                                                                 <L 74>
    var_50 = wp::add(var_4, var_24);
    var_51 = wp::sub(var_50, var_39);
    var_52 = wp::sub(var_51, var_49);
    // 2.0 * (q12 - q03),                                                                     <L 75>
    var_54 = wp::sub(var_29, var_19);
    var_55 = wp::mul(var_53, var_54);
    // 2.0 * (q13 + q02),                                                                     <L 76>
    var_57 = wp::add(var_34, var_14);
    var_58 = wp::mul(var_56, var_57);
    // 2.0 * (q12 + q03),                                                                     <L 77>
    var_60 = wp::add(var_29, var_19);
    var_61 = wp::mul(var_59, var_60);
    // q00 - q11 + q22 - q33,                                                                 <L 78>
    var_62 = wp::sub(var_4, var_24);
    var_63 = wp::add(var_62, var_39);
    var_64 = wp::sub(var_63, var_49);
    // 2.0 * (q23 - q01),                                                                     <L 79>
    var_66 = wp::sub(var_44, var_9);
    var_67 = wp::mul(var_65, var_66);
    // 2.0 * (q13 - q02),                                                                     <L 80>
    var_69 = wp::sub(var_34, var_14);
    var_70 = wp::mul(var_68, var_69);
    // 2.0 * (q23 + q01),                                                                     <L 81>
    var_72 = wp::add(var_44, var_9);
    var_73 = wp::mul(var_71, var_72);
    // q00 - q11 - q22 + q33,                                                                 <L 82>
    var_74 = wp::sub(var_4, var_24);
    var_75 = wp::sub(var_74, var_39);
    var_76 = wp::add(var_75, var_49);
    var_77 = wp::mat_t<3, 3, wp::float32>(var_52, var_55, var_58, var_61, var_64, var_67, var_70, var_73, var_76);
    return var_77;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:133
static wp::vec_t<6, wp::float32> motion_cross_0(
    wp::vec_t<6, wp::float32> var_u,
    wp::vec_t<6, wp::float32> var_v)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 2;
    wp::float32 var_5;
    wp::vec_t<3, wp::float32> var_6;
    const wp::int32 var_7 = 3;
    wp::float32 var_8;
    const wp::int32 var_9 = 4;
    wp::float32 var_10;
    const wp::int32 var_11 = 5;
    wp::float32 var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 3;
    wp::float32 var_22;
    const wp::int32 var_23 = 4;
    wp::float32 var_24;
    const wp::int32 var_25 = 5;
    wp::float32 var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::vec_t<3, wp::float32> var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::vec_t<3, wp::float32> var_30;
    wp::vec_t<3, wp::float32> var_31;
    wp::vec_t<6, wp::float32> var_32;
    //---------
    // forward
    // def motion_cross(u: wp.spatial_vector, v: wp.spatial_vector) -> wp.spatial_vector:       <L 134>
    // u0 = wp.vec3(u[0], u[1], u[2])                                                         <L 136>
    var_1 = wp::extract(var_u, var_0);
    var_3 = wp::extract(var_u, var_2);
    var_5 = wp::extract(var_u, var_4);
    var_6 = wp::vec_t<3, wp::float32>(var_1, var_3, var_5);
    // u1 = wp.vec3(u[3], u[4], u[5])                                                         <L 137>
    var_8 = wp::extract(var_u, var_7);
    var_10 = wp::extract(var_u, var_9);
    var_12 = wp::extract(var_u, var_11);
    var_13 = wp::vec_t<3, wp::float32>(var_8, var_10, var_12);
    // v0 = wp.vec3(v[0], v[1], v[2])                                                         <L 138>
    var_15 = wp::extract(var_v, var_14);
    var_17 = wp::extract(var_v, var_16);
    var_19 = wp::extract(var_v, var_18);
    var_20 = wp::vec_t<3, wp::float32>(var_15, var_17, var_19);
    // v1 = wp.vec3(v[3], v[4], v[5])                                                         <L 139>
    var_22 = wp::extract(var_v, var_21);
    var_24 = wp::extract(var_v, var_23);
    var_26 = wp::extract(var_v, var_25);
    var_27 = wp::vec_t<3, wp::float32>(var_22, var_24, var_26);
    // ang = wp.cross(u0, v0)                                                                 <L 141>
    var_28 = wp::cross(var_6, var_20);
    // vel = wp.cross(u1, v0) + wp.cross(u0, v1)                                              <L 142>
    var_29 = wp::cross(var_13, var_20);
    var_30 = wp::cross(var_6, var_27);
    var_31 = wp::add(var_29, var_30);
    // return wp.spatial_vector(ang, vel)                                                     <L 144>
    var_32 = wp::vec_t<6, wp::float32>(var_28, var_31);
    return var_32;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:120
static wp::vec_t<6, wp::float32> inert_vec_0(
    wp::vec_t<10, wp::float32> var_i,
    wp::vec_t<6, wp::float32> var_v)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 0;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 3;
    wp::float32 var_6;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 4;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 8;
    wp::float32 var_18;
    const wp::int32 var_19 = 4;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 7;
    wp::float32 var_24;
    const wp::int32 var_25 = 5;
    wp::float32 var_26;
    wp::float32 var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 3;
    wp::float32 var_30;
    const wp::int32 var_31 = 0;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::int32 var_34 = 1;
    wp::float32 var_35;
    const wp::int32 var_36 = 1;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    const wp::int32 var_40 = 5;
    wp::float32 var_41;
    const wp::int32 var_42 = 2;
    wp::float32 var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    const wp::int32 var_46 = 8;
    wp::float32 var_47;
    const wp::int32 var_48 = 3;
    wp::float32 var_49;
    wp::float32 var_50;
    wp::float32 var_51;
    const wp::int32 var_52 = 6;
    wp::float32 var_53;
    const wp::int32 var_54 = 5;
    wp::float32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    const wp::int32 var_58 = 4;
    wp::float32 var_59;
    const wp::int32 var_60 = 0;
    wp::float32 var_61;
    wp::float32 var_62;
    const wp::int32 var_63 = 5;
    wp::float32 var_64;
    const wp::int32 var_65 = 1;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::float32 var_68;
    const wp::int32 var_69 = 2;
    wp::float32 var_70;
    const wp::int32 var_71 = 2;
    wp::float32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    const wp::int32 var_75 = 7;
    wp::float32 var_76;
    const wp::int32 var_77 = 3;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 6;
    wp::float32 var_82;
    const wp::int32 var_83 = 4;
    wp::float32 var_84;
    wp::float32 var_85;
    wp::float32 var_86;
    const wp::int32 var_87 = 8;
    wp::float32 var_88;
    const wp::int32 var_89 = 1;
    wp::float32 var_90;
    wp::float32 var_91;
    const wp::int32 var_92 = 7;
    wp::float32 var_93;
    const wp::int32 var_94 = 2;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    const wp::int32 var_98 = 9;
    wp::float32 var_99;
    const wp::int32 var_100 = 3;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::int32 var_104 = 6;
    wp::float32 var_105;
    const wp::int32 var_106 = 2;
    wp::float32 var_107;
    wp::float32 var_108;
    const wp::int32 var_109 = 8;
    wp::float32 var_110;
    const wp::int32 var_111 = 0;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    const wp::int32 var_115 = 9;
    wp::float32 var_116;
    const wp::int32 var_117 = 4;
    wp::float32 var_118;
    wp::float32 var_119;
    wp::float32 var_120;
    const wp::int32 var_121 = 7;
    wp::float32 var_122;
    const wp::int32 var_123 = 0;
    wp::float32 var_124;
    wp::float32 var_125;
    const wp::int32 var_126 = 6;
    wp::float32 var_127;
    const wp::int32 var_128 = 1;
    wp::float32 var_129;
    wp::float32 var_130;
    wp::float32 var_131;
    const wp::int32 var_132 = 9;
    wp::float32 var_133;
    const wp::int32 var_134 = 5;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::vec_t<6, wp::float32> var_138;
    //---------
    // forward
    // def inert_vec(i: types.vec10, v: wp.spatial_vector) -> wp.spatial_vector:              <L 121>
    // return wp.spatial_vector(                                                              <L 123>
    // i[0] * v[0] + i[3] * v[1] + i[4] * v[2] - i[8] * v[4] + i[7] * v[5],                   <L 124>
    var_1 = wp::extract(var_i, var_0);
    var_3 = wp::extract(var_v, var_2);
    var_4 = wp::mul(var_1, var_3);
    var_6 = wp::extract(var_i, var_5);
    var_8 = wp::extract(var_v, var_7);
    var_9 = wp::mul(var_6, var_8);
    var_10 = wp::add(var_4, var_9);
    var_12 = wp::extract(var_i, var_11);
    var_14 = wp::extract(var_v, var_13);
    var_15 = wp::mul(var_12, var_14);
    var_16 = wp::add(var_10, var_15);
    var_18 = wp::extract(var_i, var_17);
    var_20 = wp::extract(var_v, var_19);
    var_21 = wp::mul(var_18, var_20);
    var_22 = wp::sub(var_16, var_21);
    var_24 = wp::extract(var_i, var_23);
    var_26 = wp::extract(var_v, var_25);
    var_27 = wp::mul(var_24, var_26);
    var_28 = wp::add(var_22, var_27);
    // i[3] * v[0] + i[1] * v[1] + i[5] * v[2] + i[8] * v[3] - i[6] * v[5],                   <L 125>
    var_30 = wp::extract(var_i, var_29);
    var_32 = wp::extract(var_v, var_31);
    var_33 = wp::mul(var_30, var_32);
    var_35 = wp::extract(var_i, var_34);
    var_37 = wp::extract(var_v, var_36);
    var_38 = wp::mul(var_35, var_37);
    var_39 = wp::add(var_33, var_38);
    var_41 = wp::extract(var_i, var_40);
    var_43 = wp::extract(var_v, var_42);
    var_44 = wp::mul(var_41, var_43);
    var_45 = wp::add(var_39, var_44);
    var_47 = wp::extract(var_i, var_46);
    var_49 = wp::extract(var_v, var_48);
    var_50 = wp::mul(var_47, var_49);
    var_51 = wp::add(var_45, var_50);
    var_53 = wp::extract(var_i, var_52);
    var_55 = wp::extract(var_v, var_54);
    var_56 = wp::mul(var_53, var_55);
    var_57 = wp::sub(var_51, var_56);
    // i[4] * v[0] + i[5] * v[1] + i[2] * v[2] - i[7] * v[3] + i[6] * v[4],                   <L 126>
    var_59 = wp::extract(var_i, var_58);
    var_61 = wp::extract(var_v, var_60);
    var_62 = wp::mul(var_59, var_61);
    var_64 = wp::extract(var_i, var_63);
    var_66 = wp::extract(var_v, var_65);
    var_67 = wp::mul(var_64, var_66);
    var_68 = wp::add(var_62, var_67);
    var_70 = wp::extract(var_i, var_69);
    var_72 = wp::extract(var_v, var_71);
    var_73 = wp::mul(var_70, var_72);
    var_74 = wp::add(var_68, var_73);
    var_76 = wp::extract(var_i, var_75);
    var_78 = wp::extract(var_v, var_77);
    var_79 = wp::mul(var_76, var_78);
    var_80 = wp::sub(var_74, var_79);
    var_82 = wp::extract(var_i, var_81);
    var_84 = wp::extract(var_v, var_83);
    var_85 = wp::mul(var_82, var_84);
    var_86 = wp::add(var_80, var_85);
    // i[8] * v[1] - i[7] * v[2] + i[9] * v[3],                                               <L 127>
    var_88 = wp::extract(var_i, var_87);
    var_90 = wp::extract(var_v, var_89);
    var_91 = wp::mul(var_88, var_90);
    var_93 = wp::extract(var_i, var_92);
    var_95 = wp::extract(var_v, var_94);
    var_96 = wp::mul(var_93, var_95);
    var_97 = wp::sub(var_91, var_96);
    var_99 = wp::extract(var_i, var_98);
    var_101 = wp::extract(var_v, var_100);
    var_102 = wp::mul(var_99, var_101);
    var_103 = wp::add(var_97, var_102);
    // i[6] * v[2] - i[8] * v[0] + i[9] * v[4],                                               <L 128>
    var_105 = wp::extract(var_i, var_104);
    var_107 = wp::extract(var_v, var_106);
    var_108 = wp::mul(var_105, var_107);
    var_110 = wp::extract(var_i, var_109);
    var_112 = wp::extract(var_v, var_111);
    var_113 = wp::mul(var_110, var_112);
    var_114 = wp::sub(var_108, var_113);
    var_116 = wp::extract(var_i, var_115);
    var_118 = wp::extract(var_v, var_117);
    var_119 = wp::mul(var_116, var_118);
    var_120 = wp::add(var_114, var_119);
    // i[7] * v[0] - i[6] * v[1] + i[9] * v[5],                                               <L 129>
    var_122 = wp::extract(var_i, var_121);
    var_124 = wp::extract(var_v, var_123);
    var_125 = wp::mul(var_122, var_124);
    var_127 = wp::extract(var_i, var_126);
    var_129 = wp::extract(var_v, var_128);
    var_130 = wp::mul(var_127, var_129);
    var_131 = wp::sub(var_125, var_130);
    var_133 = wp::extract(var_i, var_132);
    var_135 = wp::extract(var_v, var_134);
    var_136 = wp::mul(var_133, var_135);
    var_137 = wp::add(var_131, var_136);
    var_138 = wp::vec_t<6, wp::float32>({var_28, var_57, var_86, var_103, var_120, var_137});
    return var_138;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:979
static bool _actuator_target_0(
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::int32 var_objtype,
    wp::int32 var_objid,
    wp::int32 var_actuatorid)
{
    //---------
    // primal vars
    wp::vec_t<2, wp::int32>* var_0;
    const wp::int32 var_1 = 0;
    wp::int32 var_2;
    const wp::int32 var_3 = 1;
    wp::vec_t<2, wp::int32> var_4;
    bool var_5;
    const bool var_6 = false;
    wp::int32* var_7;
    wp::int32 var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    const wp::int32 var_11 = 3;
    bool var_12;
    bool var_13;
    const wp::int32 var_14 = 0;
    bool var_15;
    const wp::int32 var_16 = 1;
    bool var_17;
    const wp::int32 var_18 = 3;
    bool var_19;
    //---------
    // forward
    // def _actuator_target(                                                                  <L 980>
    // if actuator_trnid[actuatorid][0] != objid:                                             <L 990>
    var_0 = wp::address(var_actuator_trnid, var_actuatorid);
    var_4 = wp::load(var_0, var_actuator_trnid, var_3);
    var_2 = wp::extract(var_4, var_1);
    var_5 = (var_2 != var_objid);
    if (var_5) {
        // return False                                                                       <L 991>
        return var_6;
    }
    // trntype = actuator_trntype[actuatorid]                                                 <L 992>
    var_7 = wp::address(var_actuator_trntype, var_actuatorid);
    var_10 = wp::load(var_7, var_actuator_trntype, var_9);
    var_8 = wp::copy(var_10);
    // if objtype == ObjType.JOINT:                                                           <L 993>
    var_12 = (var_objtype == var_11);
    if (var_12) {
        // return trntype == TrnType.JOINT or trntype == TrnType.JOINTINPARENT                <L 994>
        var_15 = (var_8 == var_14);
        var_13 = var_15;
        if (!var_13) {
            var_17 = (var_8 == var_16);
            var_13 = var_13 || var_17;
        }
        return var_13;
    }
    // return trntype == TrnType.TENDON                                                       <L 995>
    var_19 = (var_8 == var_18);
    return var_19;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:1038
static wp::float32 actuator_target_armature_0(
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_objtype,
    wp::int32 var_objid,
    wp::int32 var_actuatorid)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::float32 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::shape_t* var_4;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    wp::shape_t var_7;
    wp::int32 var_8;
    wp::vec_t<6, wp::float32>* var_9;
    const wp::int32 var_10 = 0;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::vec_t<6, wp::float32> var_13;
    wp::shape_t* var_14;
    const wp::int32 var_15 = 0;
    wp::int32 var_16;
    wp::shape_t var_17;
    wp::int32 var_18;
    wp::float32* var_19;
    wp::float32 var_20;
    const wp::int32 var_21 = 2;
    wp::float32 var_22;
    wp::float32 var_23;
    const wp::int32 var_24 = -1;
    bool var_25;
    wp::shape_t* var_26;
    const wp::int32 var_27 = 0;
    wp::int32 var_28;
    wp::shape_t var_29;
    wp::range_t var_30;
    wp::int32 var_31;
    bool var_32;
    bool var_33;
    wp::shape_t* var_34;
    const wp::int32 var_35 = 0;
    wp::int32 var_36;
    wp::shape_t var_37;
    wp::int32 var_38;
    wp::vec_t<6, wp::float32>* var_39;
    const wp::int32 var_40 = 0;
    wp::float32 var_41;
    const wp::int32 var_42 = 2;
    wp::vec_t<6, wp::float32> var_43;
    wp::shape_t* var_44;
    const wp::int32 var_45 = 0;
    wp::int32 var_46;
    wp::shape_t var_47;
    wp::int32 var_48;
    wp::float32* var_49;
    wp::float32 var_50;
    const wp::int32 var_51 = 2;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    //---------
    // forward
    // def actuator_target_armature(                                                          <L 1039>
    // armature = float(0.0)                                                                  <L 1056>
    var_1 = wp::float(var_0);
    // if actuatorid >= 0:                                                                    <L 1059>
    var_3 = (var_actuatorid >= var_2);
    if (var_3) {
        // gear = actuator_gear[worldid % actuator_gear.shape[0], actuatorid][0]              <L 1060>
        var_4 = &(var_actuator_gear.shape);
        var_7 = wp::load(var_4);
        var_6 = wp::extract(var_7, var_5);
        var_8 = wp::mod(var_worldid, var_6);
        var_9 = wp::address(var_actuator_gear, var_8, var_actuatorid);
        var_13 = wp::load(var_9, var_actuator_gear, var_12);
        var_11 = wp::extract(var_13, var_10);
        // armature = actuator_armature[worldid % actuator_armature.shape[0], actuatorid] * gear * gear       <L 1061>
        var_14 = &(var_actuator_armature.shape);
        var_17 = wp::load(var_14);
        var_16 = wp::extract(var_17, var_15);
        var_18 = wp::mod(var_worldid, var_16);
        var_19 = wp::address(var_actuator_armature, var_18, var_actuatorid);
        var_22 = wp::load(var_19, var_actuator_armature, var_21);
        var_20 = wp::mul(var_22, var_11);
        var_23 = wp::mul(var_20, var_11);
    }
    else {
        // elif actuatorid < -1:                                                              <L 1064>
        var_25 = (var_actuatorid < var_24);
        if (var_25) {
            // for k in range(actuator_trntype.shape[0]):                                     <L 1065>
            var_26 = &(var_actuator_trntype.shape);
            var_29 = wp::load(var_26);
            var_28 = wp::extract(var_29, var_27);
            var_30 = wp::range(var_28);
            start_for_0:;
                if (iter_cmp(var_30) == 0) goto end_for_0;
                var_31 = wp::iter_next(var_30);
                // if not _actuator_target(actuator_trntype, actuator_trnid, objtype, objid, k):       <L 1066>
                var_32 = _actuator_target_0(var_actuator_trntype, var_actuator_trnid, var_objtype, var_objid, var_31);
                var_33 = wp::unot(var_32);
                if (var_33) {
                    // continue                                                               <L 1067>
                    goto start_for_0;
                }
                // gear = actuator_gear[worldid % actuator_gear.shape[0], k][0]               <L 1068>
                var_34 = &(var_actuator_gear.shape);
                var_37 = wp::load(var_34);
                var_36 = wp::extract(var_37, var_35);
                var_38 = wp::mod(var_worldid, var_36);
                var_39 = wp::address(var_actuator_gear, var_38, var_31);
                var_43 = wp::load(var_39, var_actuator_gear, var_42);
                var_41 = wp::extract(var_43, var_40);
                // armature += actuator_armature[worldid % actuator_armature.shape[0], k] * gear * gear       <L 1069>
                var_44 = &(var_actuator_armature.shape);
                var_47 = wp::load(var_44);
                var_46 = wp::extract(var_47, var_45);
                var_48 = wp::mod(var_worldid, var_46);
                var_49 = wp::address(var_actuator_armature, var_48, var_31);
                var_52 = wp::load(var_49, var_actuator_armature, var_51);
                var_50 = wp::mul(var_52, var_41);
                var_53 = wp::mul(var_50, var_41);
                var_54 = wp::add(var_1, var_53);
                wp::assign(var_1, var_54);
                goto start_for_0;
            end_for_0:;
        }
    }
    var_55 = wp::where(var_3, var_23, var_1);
    var_56 = wp::where(var_3, var_11, var_41);
    // return armature                                                                        <L 1071>
    return var_55;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:1140
static wp::float32 dof_armature_total_0(
    wp::array_t<wp::int32> var_jnt_actuatorid,
    wp::array_t<wp::int32> var_dof_jntid,
    wp::array_t<wp::float32> var_dof_armature,
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_dofid)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 1;
    wp::int32 var_3;
    const wp::int32 var_4 = 3;
    const wp::int32 var_5 = 3;
    wp::int32* var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::shape_t* var_10;
    const wp::int32 var_11 = 0;
    wp::int32 var_12;
    wp::shape_t var_13;
    wp::int32 var_14;
    wp::float32* var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    //---------
    // forward
    // def dof_armature_total(                                                                <L 1141>
    // jntid = dof_jntid[dofid]                                                               <L 1155>
    var_0 = wp::address(var_dof_jntid, var_dofid);
    var_3 = wp::load(var_0, var_dof_jntid, var_2);
    var_1 = wp::copy(var_3);
    // armature = actuator_target_armature(                                                   <L 1156>
    // actuator_trntype, actuator_trnid, actuator_armature, actuator_gear, worldid, ObjType.JOINT, jntid, jnt_actuatorid[jntid]       <L 1157>
    var_6 = wp::address(var_jnt_actuatorid, var_1);
    var_9 = wp::load(var_6, var_jnt_actuatorid, var_8);
    var_7 = actuator_target_armature_0(var_actuator_trntype, var_actuator_trnid, var_actuator_armature, var_actuator_gear, var_worldid, var_5, var_1, var_9);
    // return dof_armature[worldid % dof_armature.shape[0], dofid] + armature                 <L 1159>
    var_10 = &(var_dof_armature.shape);
    var_13 = wp::load(var_10);
    var_12 = wp::extract(var_13, var_11);
    var_14 = wp::mod(var_worldid, var_12);
    var_15 = wp::address(var_dof_armature, var_14, var_dofid);
    var_18 = wp::load(var_15, var_dof_armature, var_17);
    var_16 = wp::add(var_18, var_7);
    return var_16;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1716
static wp::float32 _phi_0(
    wp::float32 var_s,
    wp::int32 var_i)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = 1.0;
    wp::float32 var_3;
    //---------
    // forward
    // def _phi(s: float, i: int) -> float:                                                   <L 1717>
    // if i == 0:                                                                             <L 1723>
    var_1 = (var_i == var_0);
    if (var_1) {
        // return 1.0 - s                                                                     <L 1724>
        var_3 = wp::sub(var_2, var_s);
        return var_3;
    }
    // return s                                                                               <L 1725>
    return var_s;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1728
static wp::float32 eval_basis_trilinear_0(
    wp::vec_t<3, wp::float32> var_local,
    wp::int32 var_node_idx)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    wp::int32 var_1;
    const wp::int32 var_2 = 1;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::int32 var_6 = 2;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    const wp::int32 var_10 = 0;
    wp::float32 var_11;
    wp::float32 var_12;
    const wp::int32 var_13 = 1;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    //---------
    // forward
    // def eval_basis_trilinear(local: wp.vec3, node_idx: int) -> float:                      <L 1729>
    // k = node_idx & 1                                                                       <L 1735>
    var_1 = wp::bit_and(var_node_idx, var_0);
    // j = (node_idx >> 1) & 1                                                                <L 1736>
    var_3 = wp::rshift(var_node_idx, var_2);
    var_5 = wp::bit_and(var_3, var_4);
    // i = (node_idx >> 2) & 1                                                                <L 1737>
    var_7 = wp::rshift(var_node_idx, var_6);
    var_9 = wp::bit_and(var_7, var_8);
    // return _phi(local[0], i) * _phi(local[1], j) * _phi(local[2], k)                       <L 1738>
    var_11 = wp::extract(var_local, var_10);
    var_12 = _phi_0(var_11, var_9);
    var_14 = wp::extract(var_local, var_13);
    var_15 = _phi_0(var_14, var_5);
    var_16 = wp::mul(var_12, var_15);
    var_18 = wp::extract(var_local, var_17);
    var_19 = _phi_0(var_18, var_1);
    var_20 = wp::mul(var_16, var_19);
    return var_20;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:147
static wp::vec_t<6, wp::float32> motion_cross_force_0(
    wp::vec_t<6, wp::float32> var_v,
    wp::vec_t<6, wp::float32> var_f)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 2;
    wp::float32 var_5;
    wp::vec_t<3, wp::float32> var_6;
    const wp::int32 var_7 = 3;
    wp::float32 var_8;
    const wp::int32 var_9 = 4;
    wp::float32 var_10;
    const wp::int32 var_11 = 5;
    wp::float32 var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 3;
    wp::float32 var_22;
    const wp::int32 var_23 = 4;
    wp::float32 var_24;
    const wp::int32 var_25 = 5;
    wp::float32 var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::vec_t<3, wp::float32> var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::vec_t<3, wp::float32> var_30;
    wp::vec_t<3, wp::float32> var_31;
    wp::vec_t<6, wp::float32> var_32;
    //---------
    // forward
    // def motion_cross_force(v: wp.spatial_vector, f: wp.spatial_vector) -> wp.spatial_vector:       <L 148>
    // v0 = wp.vec3(v[0], v[1], v[2])                                                         <L 150>
    var_1 = wp::extract(var_v, var_0);
    var_3 = wp::extract(var_v, var_2);
    var_5 = wp::extract(var_v, var_4);
    var_6 = wp::vec_t<3, wp::float32>(var_1, var_3, var_5);
    // v1 = wp.vec3(v[3], v[4], v[5])                                                         <L 151>
    var_8 = wp::extract(var_v, var_7);
    var_10 = wp::extract(var_v, var_9);
    var_12 = wp::extract(var_v, var_11);
    var_13 = wp::vec_t<3, wp::float32>(var_8, var_10, var_12);
    // f0 = wp.vec3(f[0], f[1], f[2])                                                         <L 152>
    var_15 = wp::extract(var_f, var_14);
    var_17 = wp::extract(var_f, var_16);
    var_19 = wp::extract(var_f, var_18);
    var_20 = wp::vec_t<3, wp::float32>(var_15, var_17, var_19);
    // f1 = wp.vec3(f[3], f[4], f[5])                                                         <L 153>
    var_22 = wp::extract(var_f, var_21);
    var_24 = wp::extract(var_f, var_23);
    var_26 = wp::extract(var_f, var_25);
    var_27 = wp::vec_t<3, wp::float32>(var_22, var_24, var_26);
    // ang = wp.cross(v0, f0) + wp.cross(v1, f1)                                              <L 155>
    var_28 = wp::cross(var_6, var_20);
    var_29 = wp::cross(var_13, var_27);
    var_30 = wp::add(var_28, var_29);
    // vel = wp.cross(v0, f1)                                                                 <L 156>
    var_31 = wp::cross(var_6, var_27);
    // return wp.spatial_vector(ang, vel)                                                     <L 158>
    var_32 = wp::vec_t<6, wp::float32>(var_30, var_31);
    return var_32;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static void normalize_with_norm_0(
    wp::vec_t<3, wp::float32> var_x,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::float32 & ret_1)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::float32 var_1 = 0.0;
    bool var_2;
    const wp::float32 var_3 = 0.0;
    wp::vec_t<3, wp::float32> var_4;
    //---------
    // forward
    // def normalize_with_norm(x: Any):                                                       <L 1>
    // norm = wp.length(x)                                                                    <L 2>
    var_0 = wp::length(var_x);
    // if norm == 0.0:                                                                        <L 3>
    var_2 = (var_0 == var_1);
    if (var_2) {
        // return x, 0.0                                                                      <L 4>
        ret_0 = var_x;
        ret_1 = var_3;
        return;
    }
    // return x / norm, norm                                                                  <L 5>
    var_4 = wp::div(var_x, var_0);
    ret_0 = var_4;
    ret_1 = var_0;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1931
static void get_face_metadata_0(
    wp::int32 var_cellnum_x,
    wp::int32 var_cellnum_y,
    wp::int32 var_cellnum_z,
    wp::int32 var_face_elem_idx,
    wp::int32 var_order_abs,
    wp::int32 & ret_0,
    wp::int32 & ret_1,
    wp::int32 & ret_2,
    wp::int32 & ret_3,
    wp::int32 & ret_4,
    wp::int32 & ret_5)
{
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    const wp::int32 var_3 = 0;
    const wp::int32 var_4 = 0;
    bool var_5;
    const wp::int32 var_6 = 0;
    wp::int32 var_7;
    const wp::int32 var_8 = 2;
    wp::int32 var_9;
    bool var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    const wp::int32 var_13 = 2;
    wp::int32 var_14;
    wp::int32 var_15;
    bool var_16;
    const wp::int32 var_17 = 2;
    const wp::int32 var_18 = 2;
    wp::int32 var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 2;
    wp::int32 var_22;
    const wp::int32 var_23 = 2;
    wp::int32 var_24;
    wp::int32 var_25;
    bool var_26;
    const wp::int32 var_27 = 3;
    const wp::int32 var_28 = 2;
    wp::int32 var_29;
    wp::int32 var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 2;
    wp::int32 var_33;
    const wp::int32 var_34 = 2;
    wp::int32 var_35;
    wp::int32 var_36;
    wp::int32 var_37;
    bool var_38;
    const wp::int32 var_39 = 4;
    const wp::int32 var_40 = 2;
    wp::int32 var_41;
    wp::int32 var_42;
    const wp::int32 var_43 = 2;
    wp::int32 var_44;
    wp::int32 var_45;
    const wp::int32 var_46 = 5;
    const wp::int32 var_47 = 2;
    wp::int32 var_48;
    wp::int32 var_49;
    const wp::int32 var_50 = 2;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::int32 var_53;
    wp::int32 var_54;
    wp::int32 var_55;
    wp::int32 var_56;
    wp::int32 var_57;
    wp::int32 var_58;
    wp::int32 var_59;
    wp::int32 var_60;
    wp::int32 var_61;
    wp::int32 var_62;
    wp::int32 var_63;
    const wp::int32 var_64 = 2;
    wp::int32 var_65;
    const wp::int32 var_66 = 0;
    bool var_67;
    const wp::int32 var_68 = 0;
    bool var_69;
    const wp::int32 var_70 = 1;
    bool var_71;
    wp::int32 var_72;
    bool var_73;
    const wp::int32 var_74 = 2;
    bool var_75;
    const wp::int32 var_76 = 3;
    bool var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::int32 var_80;
    wp::int32 var_81;
    const wp::int32 var_82 = 0;
    const wp::int32 var_83 = 0;
    bool var_84;
    wp::int32 var_85;
    const wp::int32 var_86 = 1;
    bool var_87;
    wp::int32 var_88;
    wp::int32 var_89;
    wp::int32 var_90;
    wp::int32 var_91;
    const wp::int32 var_92 = 2;
    wp::int32 var_93;
    wp::int32 var_94;
    wp::int32 var_95;
    wp::int32 var_96;
    wp::int32 var_97;
    wp::int32 var_98;
    const wp::int32 var_99 = 1;
    wp::int32 var_100;
    wp::int32 var_101;
    const wp::int32 var_102 = 1;
    wp::int32 var_103;
    //---------
    // forward
    // def get_face_metadata(                                                                 <L 1932>
    // size01 = cellnum_y * cellnum_z                                                         <L 1940>
    var_0 = wp::mul(var_cellnum_y, var_cellnum_z);
    // size23 = cellnum_x * cellnum_z                                                         <L 1941>
    var_1 = wp::mul(var_cellnum_x, var_cellnum_z);
    // size45 = cellnum_x * cellnum_y                                                         <L 1942>
    var_2 = wp::mul(var_cellnum_x, var_cellnum_y);
    // face_id = 0                                                                            <L 1944>
    // within_face = 0                                                                        <L 1945>
    // if face_elem_idx < size01:                                                             <L 1947>
    var_5 = (var_face_elem_idx < var_0);
    if (var_5) {
        // face_id = 0                                                                        <L 1948>
        // within_face = face_elem_idx                                                        <L 1949>
        var_7 = wp::copy(var_face_elem_idx);
    }
    else {
        // elif face_elem_idx < 2 * size01:                                                   <L 1950>
        var_9 = wp::mul(var_8, var_0);
        var_10 = (var_face_elem_idx < var_9);
        if (var_10) {
            // face_id = 1                                                                    <L 1951>
            // within_face = face_elem_idx - size01                                           <L 1952>
            var_12 = wp::sub(var_face_elem_idx, var_0);
        }
        else {
            // elif face_elem_idx < 2 * size01 + size23:                                      <L 1953>
            var_14 = wp::mul(var_13, var_0);
            var_15 = wp::add(var_14, var_1);
            var_16 = (var_face_elem_idx < var_15);
            if (var_16) {
                // face_id = 2                                                                <L 1954>
                // within_face = face_elem_idx - 2 * size01                                   <L 1955>
                var_19 = wp::mul(var_18, var_0);
                var_20 = wp::sub(var_face_elem_idx, var_19);
            }
            else {
                // elif face_elem_idx < 2 * size01 + 2 * size23:                              <L 1956>
                var_22 = wp::mul(var_21, var_0);
                var_24 = wp::mul(var_23, var_1);
                var_25 = wp::add(var_22, var_24);
                var_26 = (var_face_elem_idx < var_25);
                if (var_26) {
                    // face_id = 3                                                            <L 1957>
                    // within_face = face_elem_idx - 2 * size01 - size23                      <L 1958>
                    var_29 = wp::mul(var_28, var_0);
                    var_30 = wp::sub(var_face_elem_idx, var_29);
                    var_31 = wp::sub(var_30, var_1);
                }
                else {
                    // elif face_elem_idx < 2 * size01 + 2 * size23 + size45:                 <L 1959>
                    var_33 = wp::mul(var_32, var_0);
                    var_35 = wp::mul(var_34, var_1);
                    var_36 = wp::add(var_33, var_35);
                    var_37 = wp::add(var_36, var_2);
                    var_38 = (var_face_elem_idx < var_37);
                    if (var_38) {
                        // face_id = 4                                                        <L 1960>
                        // within_face = face_elem_idx - 2 * size01 - 2 * size23              <L 1961>
                        var_41 = wp::mul(var_40, var_0);
                        var_42 = wp::sub(var_face_elem_idx, var_41);
                        var_44 = wp::mul(var_43, var_1);
                        var_45 = wp::sub(var_42, var_44);
                    }
                    else {
                        // face_id = 5                                                        <L 1963>
                        // within_face = face_elem_idx - 2 * size01 - 2 * size23 - size45       <L 1964>
                        var_48 = wp::mul(var_47, var_0);
                        var_49 = wp::sub(var_face_elem_idx, var_48);
                        var_51 = wp::mul(var_50, var_1);
                        var_52 = wp::sub(var_49, var_51);
                        var_53 = wp::sub(var_52, var_2);
                    }
                    var_54 = wp::where(var_38, var_39, var_46);
                    var_55 = wp::where(var_38, var_45, var_53);
                }
                var_56 = wp::where(var_26, var_27, var_54);
                var_57 = wp::where(var_26, var_31, var_55);
            }
            var_58 = wp::where(var_16, var_17, var_56);
            var_59 = wp::where(var_16, var_20, var_57);
        }
        var_60 = wp::where(var_10, var_11, var_58);
        var_61 = wp::where(var_10, var_12, var_59);
    }
    var_62 = wp::where(var_5, var_6, var_60);
    var_63 = wp::where(var_5, var_7, var_61);
    // normal_axis = face_id // 2                                                             <L 1966>
    var_65 = wp::floordiv(var_62, var_64);
    // c1 = 0                                                                                 <L 1968>
    // if face_id == 0 or face_id == 1:                                                       <L 1969>
    var_69 = (var_62 == var_68);
    var_67 = var_69;
    if (!var_67) {
        var_71 = (var_62 == var_70);
        var_67 = var_67 || var_71;
    }
    if (var_67) {
        // c1 = cellnum_z                                                                     <L 1970>
        var_72 = wp::copy(var_cellnum_z);
    }
    else {
        // elif face_id == 2 or face_id == 3:                                                 <L 1971>
        var_75 = (var_62 == var_74);
        var_73 = var_75;
        if (!var_73) {
            var_77 = (var_62 == var_76);
            var_73 = var_73 || var_77;
        }
        if (var_73) {
            // c1 = cellnum_x                                                                 <L 1972>
            var_78 = wp::copy(var_cellnum_x);
        }
        else {
            // c1 = cellnum_y                                                                 <L 1974>
            var_79 = wp::copy(var_cellnum_y);
        }
        var_80 = wp::where(var_73, var_78, var_79);
    }
    var_81 = wp::where(var_67, var_72, var_80);
    // fixed_dim = 0                                                                          <L 1976>
    // if normal_axis == 0:                                                                   <L 1977>
    var_84 = (var_65 == var_83);
    if (var_84) {
        // fixed_dim = cellnum_x                                                              <L 1978>
        var_85 = wp::copy(var_cellnum_x);
    }
    else {
        // elif normal_axis == 1:                                                             <L 1979>
        var_87 = (var_65 == var_86);
        if (var_87) {
            // fixed_dim = cellnum_y                                                          <L 1980>
            var_88 = wp::copy(var_cellnum_y);
        }
        else {
            // fixed_dim = cellnum_z                                                          <L 1982>
            var_89 = wp::copy(var_cellnum_z);
        }
        var_90 = wp::where(var_87, var_88, var_89);
    }
    var_91 = wp::where(var_84, var_85, var_90);
    // g_fixed = (face_id % 2) * fixed_dim * order_abs                                        <L 1983>
    var_93 = wp::mod(var_62, var_92);
    var_94 = wp::mul(var_93, var_91);
    var_95 = wp::mul(var_94, var_order_abs);
    // q0 = within_face // c1                                                                 <L 1985>
    var_96 = wp::floordiv(var_63, var_81);
    // q1 = within_face % c1                                                                  <L 1986>
    var_97 = wp::mod(var_63, var_81);
    // ny_g = cellnum_y * order_abs + 1                                                       <L 1988>
    var_98 = wp::mul(var_cellnum_y, var_order_abs);
    var_100 = wp::add(var_98, var_99);
    // nz_g = cellnum_z * order_abs + 1                                                       <L 1989>
    var_101 = wp::mul(var_cellnum_z, var_order_abs);
    var_103 = wp::add(var_101, var_102);
    // return normal_axis, g_fixed, q0, q1, ny_g, nz_g                                        <L 1991>
    ret_0 = var_65;
    ret_1 = var_95;
    ret_2 = var_96;
    ret_3 = var_97;
    ret_4 = var_100;
    ret_5 = var_103;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:481
static void eig3_0(
    wp::mat_t<3, 3, wp::float32> var_A_in,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::mat_t<3, 3, wp::float32> & ret_1)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::float32 var_1;
    const wp::int32 var_2 = 0;
    const wp::int32 var_3 = 0;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 2;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 1;
    const wp::int32 var_16 = 0;
    wp::float32 var_17;
    wp::float32 var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 1;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    const wp::int32 var_24 = 2;
    wp::float32 var_25;
    wp::float32 var_26;
    wp::float32 var_27;
    const wp::int32 var_28 = 2;
    const wp::int32 var_29 = 0;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    const wp::int32 var_33 = 1;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    const wp::int32 var_37 = 2;
    wp::float32 var_38;
    wp::float32 var_39;
    wp::float32 var_40;
    const wp::float32 var_41 = 1.0;
    const wp::float32 var_42 = 0.0;
    const wp::float32 var_43 = 0.0;
    const wp::float32 var_44 = 0.0;
    const wp::float32 var_45 = 1.0;
    const wp::float32 var_46 = 0.0;
    const wp::float32 var_47 = 0.0;
    const wp::float32 var_48 = 0.0;
    const wp::float32 var_49 = 1.0;
    wp::mat_t<3, 3, wp::float32> var_50;
    const wp::float32 var_51 = 0.0;
    bool var_52;
    const wp::float32 var_53 = 0.0;
    const wp::float32 var_54 = 0.0;
    const wp::float32 var_55 = 0.0;
    wp::vec_t<3, wp::float32> var_56;
    const wp::float32 var_57 = 2e-06;
    wp::float32 var_58;
    const wp::int32 var_59 = 12;
    wp::range_t var_60;
    wp::int32 var_61;
    wp::mat_t<3, 3, wp::float32> var_62;
    wp::mat_t<3, 3, wp::float32> var_63;
    wp::mat_t<3, 3, wp::float32> var_64;
    const wp::int32 var_65 = 0;
    const wp::int32 var_66 = 1;
    wp::float32 var_67;
    wp::float32 var_68;
    const wp::int32 var_69 = 0;
    const wp::int32 var_70 = 2;
    wp::float32 var_71;
    wp::float32 var_72;
    const wp::int32 var_73 = 1;
    const wp::int32 var_74 = 2;
    wp::float32 var_75;
    wp::float32 var_76;
    const wp::int32 var_77 = 0;
    wp::int32 var_78;
    const wp::int32 var_79 = 1;
    wp::int32 var_80;
    wp::float32 var_81;
    bool var_82;
    const wp::int32 var_83 = 0;
    wp::int32 var_84;
    const wp::int32 var_85 = 2;
    wp::int32 var_86;
    wp::float32 var_87;
    wp::int32 var_88;
    wp::int32 var_89;
    wp::float32 var_90;
    bool var_91;
    const wp::int32 var_92 = 1;
    wp::int32 var_93;
    const wp::int32 var_94 = 2;
    wp::int32 var_95;
    wp::float32 var_96;
    wp::int32 var_97;
    wp::int32 var_98;
    wp::float32 var_99;
    bool var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::float32 var_104;
    const wp::float32 var_105 = 2.0;
    wp::float32 var_106;
    wp::float32 var_107;
    const wp::float32 var_108 = 0.0;
    bool var_109;
    const wp::float32 var_110 = 1.0;
    const wp::float32 var_111 = 1.0;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    const wp::float32 var_117 = -1.0;
    wp::float32 var_118;
    const wp::float32 var_119 = 1.0;
    wp::float32 var_120;
    wp::float32 var_121;
    wp::float32 var_122;
    wp::float32 var_123;
    wp::float32 var_124;
    wp::float32 var_125;
    const wp::float32 var_126 = 1.0;
    const wp::float32 var_127 = 1.0;
    wp::float32 var_128;
    wp::float32 var_129;
    wp::float32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    const wp::int32 var_133 = 0;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::float32 var_138;
    wp::float32 var_139;
    wp::float32 var_140;
    wp::float32 var_141;
    const wp::int32 var_142 = 1;
    wp::float32 var_143;
    wp::float32 var_144;
    wp::float32 var_145;
    wp::float32 var_146;
    wp::float32 var_147;
    wp::float32 var_148;
    wp::float32 var_149;
    wp::float32 var_150;
    const wp::int32 var_151 = 2;
    wp::float32 var_152;
    wp::float32 var_153;
    wp::float32 var_154;
    wp::float32 var_155;
    wp::float32 var_156;
    wp::float32 var_157;
    wp::float32 var_158;
    wp::float32 var_159;
    wp::mat_t<3, 3, wp::float32> var_160;
    wp::mat_t<3, 3, wp::float32> var_161;
    wp::mat_t<3, 3, wp::float32> var_162;
    const wp::int32 var_163 = 0;
    const wp::int32 var_164 = 0;
    wp::float32 var_165;
    const wp::int32 var_166 = 1;
    const wp::int32 var_167 = 1;
    wp::float32 var_168;
    const wp::int32 var_169 = 2;
    const wp::int32 var_170 = 2;
    wp::float32 var_171;
    wp::vec_t<3, wp::float32> var_172;
    const wp::int32 var_173 = 0;
    wp::float32 var_174;
    const wp::int32 var_175 = 1;
    wp::float32 var_176;
    bool var_177;
    const wp::int32 var_178 = 0;
    wp::float32 var_179;
    const wp::int32 var_180 = 1;
    wp::float32 var_181;
    const wp::int32 var_182 = 0;
    const wp::int32 var_183 = 1;
    const wp::int32 var_184 = 0;
    const wp::int32 var_185 = 0;
    wp::float32 var_186;
    const wp::int32 var_187 = 1;
    wp::float32 var_188;
    const wp::int32 var_189 = 0;
    const wp::int32 var_190 = 1;
    const wp::int32 var_191 = 1;
    const wp::int32 var_192 = 0;
    wp::float32 var_193;
    const wp::int32 var_194 = 1;
    wp::float32 var_195;
    const wp::int32 var_196 = 0;
    const wp::int32 var_197 = 1;
    const wp::int32 var_198 = 2;
    const wp::int32 var_199 = 0;
    wp::float32 var_200;
    const wp::int32 var_201 = 1;
    wp::float32 var_202;
    const wp::int32 var_203 = 0;
    const wp::int32 var_204 = 1;
    wp::int32 var_205;
    const wp::int32 var_206 = 1;
    wp::float32 var_207;
    const wp::int32 var_208 = 2;
    wp::float32 var_209;
    bool var_210;
    const wp::int32 var_211 = 1;
    wp::float32 var_212;
    const wp::int32 var_213 = 2;
    wp::float32 var_214;
    const wp::int32 var_215 = 1;
    const wp::int32 var_216 = 2;
    const wp::int32 var_217 = 0;
    const wp::int32 var_218 = 1;
    wp::float32 var_219;
    const wp::int32 var_220 = 2;
    wp::float32 var_221;
    const wp::int32 var_222 = 1;
    const wp::int32 var_223 = 2;
    const wp::int32 var_224 = 1;
    const wp::int32 var_225 = 1;
    wp::float32 var_226;
    const wp::int32 var_227 = 2;
    wp::float32 var_228;
    const wp::int32 var_229 = 1;
    const wp::int32 var_230 = 2;
    const wp::int32 var_231 = 2;
    const wp::int32 var_232 = 1;
    wp::float32 var_233;
    const wp::int32 var_234 = 2;
    wp::float32 var_235;
    const wp::int32 var_236 = 1;
    const wp::int32 var_237 = 2;
    wp::int32 var_238;
    wp::float32 var_239;
    wp::float32 var_240;
    const wp::int32 var_241 = 0;
    wp::float32 var_242;
    const wp::int32 var_243 = 1;
    wp::float32 var_244;
    bool var_245;
    const wp::int32 var_246 = 0;
    wp::float32 var_247;
    const wp::int32 var_248 = 1;
    wp::float32 var_249;
    const wp::int32 var_250 = 0;
    const wp::int32 var_251 = 1;
    const wp::int32 var_252 = 0;
    const wp::int32 var_253 = 0;
    wp::float32 var_254;
    const wp::int32 var_255 = 1;
    wp::float32 var_256;
    const wp::int32 var_257 = 0;
    const wp::int32 var_258 = 1;
    const wp::int32 var_259 = 1;
    const wp::int32 var_260 = 0;
    wp::float32 var_261;
    const wp::int32 var_262 = 1;
    wp::float32 var_263;
    const wp::int32 var_264 = 0;
    const wp::int32 var_265 = 1;
    const wp::int32 var_266 = 2;
    const wp::int32 var_267 = 0;
    wp::float32 var_268;
    const wp::int32 var_269 = 1;
    wp::float32 var_270;
    const wp::int32 var_271 = 0;
    const wp::int32 var_272 = 1;
    wp::int32 var_273;
    wp::float32 var_274;
    wp::float32 var_275;
    //---------
    // forward
    // def eig3(                                                                              <L 482>
    // scale = float(0.0)                                                                     <L 490>
    var_1 = wp::float(var_0);
    // for row in range(3):                                                                   <L 491>
    // for col in range(3):                                                                   <L 492>
    // scale = wp.max(scale, wp.abs(A_in[row, col]))                                          <L 493>
    var_4 = wp::extract(var_A_in, var_2, var_3);
    var_5 = wp::abs(var_4);
    var_6 = wp::max(var_1, var_5);
    var_8 = wp::extract(var_A_in, var_2, var_7);
    var_9 = wp::abs(var_8);
    var_10 = wp::max(var_6, var_9);
    var_12 = wp::extract(var_A_in, var_2, var_11);
    var_13 = wp::abs(var_12);
    var_14 = wp::max(var_10, var_13);
    // for col in range(3):                                                                   <L 492>
    // scale = wp.max(scale, wp.abs(A_in[row, col]))                                          <L 493>
    var_17 = wp::extract(var_A_in, var_15, var_16);
    var_18 = wp::abs(var_17);
    var_19 = wp::max(var_14, var_18);
    var_21 = wp::extract(var_A_in, var_15, var_20);
    var_22 = wp::abs(var_21);
    var_23 = wp::max(var_19, var_22);
    var_25 = wp::extract(var_A_in, var_15, var_24);
    var_26 = wp::abs(var_25);
    var_27 = wp::max(var_23, var_26);
    // for col in range(3):                                                                   <L 492>
    // scale = wp.max(scale, wp.abs(A_in[row, col]))                                          <L 493>
    var_30 = wp::extract(var_A_in, var_28, var_29);
    var_31 = wp::abs(var_30);
    var_32 = wp::max(var_27, var_31);
    var_34 = wp::extract(var_A_in, var_28, var_33);
    var_35 = wp::abs(var_34);
    var_36 = wp::max(var_32, var_35);
    var_38 = wp::extract(var_A_in, var_28, var_37);
    var_39 = wp::abs(var_38);
    var_40 = wp::max(var_36, var_39);
    // V = wp.mat33(                                                                          <L 495>
    // 1.0,                                                                                   <L 496>
    // 0.0,                                                                                   <L 497>
    // 0.0,                                                                                   <L 498>
    // 0.0,                                                                                   <L 499>
    // 1.0,                                                                                   <L 500>
    // 0.0,                                                                                   <L 501>
    // 0.0,                                                                                   <L 502>
    // 0.0,                                                                                   <L 503>
    // 1.0,                                                                                   <L 504>
    var_50 = wp::mat_t<3, 3, wp::float32>(var_41, var_42, var_43, var_44, var_45, var_46, var_47, var_48, var_49);
    // if scale == 0.0:                                                                       <L 506>
    var_52 = (var_40 == var_51);
    if (var_52) {
        // return wp.vec3(0.0, 0.0, 0.0), V                                                   <L 507>
        var_56 = wp::vec_t<3, wp::float32>(var_53, var_54, var_55);
        ret_0 = var_56;
        ret_1 = var_50;
        return;
    }
    // tol = scale * 2.0e-6                                                                   <L 509>
    var_58 = wp::mul(var_40, var_57);
    // for _iter in range(12):                                                                <L 510>
    var_60 = wp::range(var_59);
    start_for_1:;
        if (iter_cmp(var_60) == 0) goto end_for_1;
        var_61 = wp::iter_next(var_60);
        // D = wp.transpose(V) @ A_in @ V                                                     <L 511>
        var_62 = wp::transpose(var_50);
        var_63 = wp::mul(var_62, var_A_in);
        var_64 = wp::mul(var_63, var_50);
        // d01 = wp.abs(D[0, 1])                                                              <L 512>
        var_67 = wp::extract(var_64, var_65, var_66);
        var_68 = wp::abs(var_67);
        // d02 = wp.abs(D[0, 2])                                                              <L 513>
        var_71 = wp::extract(var_64, var_69, var_70);
        var_72 = wp::abs(var_71);
        // d12 = wp.abs(D[1, 2])                                                              <L 514>
        var_75 = wp::extract(var_64, var_73, var_74);
        var_76 = wp::abs(var_75);
        // p = int(0)                                                                         <L 515>
        var_78 = wp::int(var_77);
        // q = int(1)                                                                         <L 516>
        var_80 = wp::int(var_79);
        // max_od = d01                                                                       <L 517>
        var_81 = wp::copy(var_68);
        // if d02 > max_od:                                                                   <L 518>
        var_82 = (var_72 > var_81);
        if (var_82) {
            // p = int(0)                                                                     <L 519>
            var_84 = wp::int(var_83);
            // q = int(2)                                                                     <L 520>
            var_86 = wp::int(var_85);
            // max_od = d02                                                                   <L 521>
            var_87 = wp::copy(var_72);
        }
        var_88 = wp::where(var_82, var_84, var_78);
        var_89 = wp::where(var_82, var_86, var_80);
        var_90 = wp::where(var_82, var_87, var_81);
        // if d12 > max_od:                                                                   <L 522>
        var_91 = (var_76 > var_90);
        if (var_91) {
            // p = int(1)                                                                     <L 523>
            var_93 = wp::int(var_92);
            // q = int(2)                                                                     <L 524>
            var_95 = wp::int(var_94);
            // max_od = d12                                                                   <L 525>
            var_96 = wp::copy(var_76);
        }
        var_97 = wp::where(var_91, var_93, var_88);
        var_98 = wp::where(var_91, var_95, var_89);
        var_99 = wp::where(var_91, var_96, var_90);
        // if max_od <= tol:                                                                  <L 526>
        var_100 = (var_99 <= var_58);
        if (var_100) {
            // break                                                                          <L 527>
            goto end_for_1;
        }
        // Dpq = D[p, q]                                                                      <L 529>
        var_101 = wp::extract(var_64, var_97, var_98);
        // tau = (D[q, q] - D[p, p]) / (2.0 * Dpq)                                            <L 530>
        var_102 = wp::extract(var_64, var_98, var_98);
        var_103 = wp::extract(var_64, var_97, var_97);
        var_104 = wp::sub(var_102, var_103);
        var_106 = wp::mul(var_105, var_101);
        var_107 = wp::div(var_104, var_106);
        // t = 1.0 / (tau + wp.sqrt(1.0 + tau * tau)) if tau >= 0.0 else -1.0 / (-tau + wp.sqrt(1.0 + tau * tau))       <L 531>
        var_109 = (var_107 >= var_108);
        if (var_109) {
            var_112 = wp::mul(var_107, var_107);
            var_113 = wp::add(var_111, var_112);
            var_114 = wp::sqrt(var_113);
            var_115 = wp::add(var_107, var_114);
            var_116 = wp::div(var_110, var_115);
        }
        else {
            var_118 = wp::neg(var_107);
            var_120 = wp::mul(var_107, var_107);
            var_121 = wp::add(var_119, var_120);
            var_122 = wp::sqrt(var_121);
            var_123 = wp::add(var_118, var_122);
            var_124 = wp::div(var_117, var_123);
        }
        var_125 = wp::where(var_109, var_116, var_124);
        // cos_t = 1.0 / wp.sqrt(1.0 + t * t)                                                 <L 532>
        var_128 = wp::mul(var_125, var_125);
        var_129 = wp::add(var_127, var_128);
        var_130 = wp::sqrt(var_129);
        var_131 = wp::div(var_126, var_130);
        // sin_t = t * cos_t                                                                  <L 533>
        var_132 = wp::mul(var_125, var_131);
        // for i in range(3):                                                                 <L 534>
        // vip = V[i, p]                                                                      <L 535>
        var_134 = wp::extract(var_50, var_133, var_97);
        // viq = V[i, q]                                                                      <L 536>
        var_135 = wp::extract(var_50, var_133, var_98);
        // V[i, p] = cos_t * vip - sin_t * viq                                                <L 537>
        var_136 = wp::mul(var_131, var_134);
        var_137 = wp::mul(var_132, var_135);
        var_138 = wp::sub(var_136, var_137);
        wp::assign_inplace(var_50, var_133, var_97, var_138);
        // V[i, q] = sin_t * vip + cos_t * viq                                                <L 538>
        var_139 = wp::mul(var_132, var_134);
        var_140 = wp::mul(var_131, var_135);
        var_141 = wp::add(var_139, var_140);
        wp::assign_inplace(var_50, var_133, var_98, var_141);
        // vip = V[i, p]                                                                      <L 535>
        var_143 = wp::extract(var_50, var_142, var_97);
        // viq = V[i, q]                                                                      <L 536>
        var_144 = wp::extract(var_50, var_142, var_98);
        // V[i, p] = cos_t * vip - sin_t * viq                                                <L 537>
        var_145 = wp::mul(var_131, var_143);
        var_146 = wp::mul(var_132, var_144);
        var_147 = wp::sub(var_145, var_146);
        wp::assign_inplace(var_50, var_142, var_97, var_147);
        // V[i, q] = sin_t * vip + cos_t * viq                                                <L 538>
        var_148 = wp::mul(var_132, var_143);
        var_149 = wp::mul(var_131, var_144);
        var_150 = wp::add(var_148, var_149);
        wp::assign_inplace(var_50, var_142, var_98, var_150);
        // vip = V[i, p]                                                                      <L 535>
        var_152 = wp::extract(var_50, var_151, var_97);
        // viq = V[i, q]                                                                      <L 536>
        var_153 = wp::extract(var_50, var_151, var_98);
        // V[i, p] = cos_t * vip - sin_t * viq                                                <L 537>
        var_154 = wp::mul(var_131, var_152);
        var_155 = wp::mul(var_132, var_153);
        var_156 = wp::sub(var_154, var_155);
        wp::assign_inplace(var_50, var_151, var_97, var_156);
        // V[i, q] = sin_t * vip + cos_t * viq                                                <L 538>
        var_157 = wp::mul(var_132, var_152);
        var_158 = wp::mul(var_131, var_153);
        var_159 = wp::add(var_157, var_158);
        wp::assign_inplace(var_50, var_151, var_98, var_159);
        goto start_for_1;
    end_for_1:;
    // D = wp.transpose(V) @ A_in @ V                                                         <L 540>
    var_160 = wp::transpose(var_50);
    var_161 = wp::mul(var_160, var_A_in);
    var_162 = wp::mul(var_161, var_50);
    // eigval = wp.vec3(D[0, 0], D[1, 1], D[2, 2])                                            <L 541>
    var_165 = wp::extract(var_162, var_163, var_164);
    var_168 = wp::extract(var_162, var_166, var_167);
    var_171 = wp::extract(var_162, var_169, var_170);
    var_172 = wp::vec_t<3, wp::float32>(var_165, var_168, var_171);
    // if eigval[0] < eigval[1]:                                                              <L 544>
    var_174 = wp::extract(var_172, var_173);
    var_176 = wp::extract(var_172, var_175);
    var_177 = (var_174 < var_176);
    if (var_177) {
        // t_val = eigval[0]                                                                  <L 545>
        var_179 = wp::extract(var_172, var_178);
        // eigval[0] = eigval[1]                                                              <L 546>
        var_181 = wp::extract(var_172, var_180);
        wp::assign_inplace(var_172, var_182, var_181);
        // eigval[1] = t_val                                                                  <L 547>
        wp::assign_inplace(var_172, var_183, var_179);
        // for i in range(3):                                                                 <L 548>
        // tmp_v = V[i, 0]                                                                    <L 549>
        var_186 = wp::extract(var_50, var_184, var_185);
        // V[i, 0] = V[i, 1]                                                                  <L 550>
        var_188 = wp::extract(var_50, var_184, var_187);
        wp::assign_inplace(var_50, var_184, var_189, var_188);
        // V[i, 1] = tmp_v                                                                    <L 551>
        wp::assign_inplace(var_50, var_184, var_190, var_186);
        // tmp_v = V[i, 0]                                                                    <L 549>
        var_193 = wp::extract(var_50, var_191, var_192);
        // V[i, 0] = V[i, 1]                                                                  <L 550>
        var_195 = wp::extract(var_50, var_191, var_194);
        wp::assign_inplace(var_50, var_191, var_196, var_195);
        // V[i, 1] = tmp_v                                                                    <L 551>
        wp::assign_inplace(var_50, var_191, var_197, var_193);
        // tmp_v = V[i, 0]                                                                    <L 549>
        var_200 = wp::extract(var_50, var_198, var_199);
        // V[i, 0] = V[i, 1]                                                                  <L 550>
        var_202 = wp::extract(var_50, var_198, var_201);
        wp::assign_inplace(var_50, var_198, var_203, var_202);
        // V[i, 1] = tmp_v                                                                    <L 551>
        wp::assign_inplace(var_50, var_198, var_204, var_200);
    }
    var_205 = wp::where(var_177, var_198, var_151);
    // if eigval[1] < eigval[2]:                                                              <L 552>
    var_207 = wp::extract(var_172, var_206);
    var_209 = wp::extract(var_172, var_208);
    var_210 = (var_207 < var_209);
    if (var_210) {
        // t_val = eigval[1]                                                                  <L 553>
        var_212 = wp::extract(var_172, var_211);
        // eigval[1] = eigval[2]                                                              <L 554>
        var_214 = wp::extract(var_172, var_213);
        wp::assign_inplace(var_172, var_215, var_214);
        // eigval[2] = t_val                                                                  <L 555>
        wp::assign_inplace(var_172, var_216, var_212);
        // for i in range(3):                                                                 <L 556>
        // tmp_v = V[i, 1]                                                                    <L 557>
        var_219 = wp::extract(var_50, var_217, var_218);
        // V[i, 1] = V[i, 2]                                                                  <L 558>
        var_221 = wp::extract(var_50, var_217, var_220);
        wp::assign_inplace(var_50, var_217, var_222, var_221);
        // V[i, 2] = tmp_v                                                                    <L 559>
        wp::assign_inplace(var_50, var_217, var_223, var_219);
        // tmp_v = V[i, 1]                                                                    <L 557>
        var_226 = wp::extract(var_50, var_224, var_225);
        // V[i, 1] = V[i, 2]                                                                  <L 558>
        var_228 = wp::extract(var_50, var_224, var_227);
        wp::assign_inplace(var_50, var_224, var_229, var_228);
        // V[i, 2] = tmp_v                                                                    <L 559>
        wp::assign_inplace(var_50, var_224, var_230, var_226);
        // tmp_v = V[i, 1]                                                                    <L 557>
        var_233 = wp::extract(var_50, var_231, var_232);
        // V[i, 1] = V[i, 2]                                                                  <L 558>
        var_235 = wp::extract(var_50, var_231, var_234);
        wp::assign_inplace(var_50, var_231, var_236, var_235);
        // V[i, 2] = tmp_v                                                                    <L 559>
        wp::assign_inplace(var_50, var_231, var_237, var_233);
    }
    var_238 = wp::where(var_210, var_231, var_205);
    var_239 = wp::where(var_210, var_212, var_179);
    var_240 = wp::where(var_210, var_233, var_200);
    // if eigval[0] < eigval[1]:                                                              <L 560>
    var_242 = wp::extract(var_172, var_241);
    var_244 = wp::extract(var_172, var_243);
    var_245 = (var_242 < var_244);
    if (var_245) {
        // t_val = eigval[0]                                                                  <L 561>
        var_247 = wp::extract(var_172, var_246);
        // eigval[0] = eigval[1]                                                              <L 562>
        var_249 = wp::extract(var_172, var_248);
        wp::assign_inplace(var_172, var_250, var_249);
        // eigval[1] = t_val                                                                  <L 563>
        wp::assign_inplace(var_172, var_251, var_247);
        // for i in range(3):                                                                 <L 564>
        // tmp_v = V[i, 0]                                                                    <L 565>
        var_254 = wp::extract(var_50, var_252, var_253);
        // V[i, 0] = V[i, 1]                                                                  <L 566>
        var_256 = wp::extract(var_50, var_252, var_255);
        wp::assign_inplace(var_50, var_252, var_257, var_256);
        // V[i, 1] = tmp_v                                                                    <L 567>
        wp::assign_inplace(var_50, var_252, var_258, var_254);
        // tmp_v = V[i, 0]                                                                    <L 565>
        var_261 = wp::extract(var_50, var_259, var_260);
        // V[i, 0] = V[i, 1]                                                                  <L 566>
        var_263 = wp::extract(var_50, var_259, var_262);
        wp::assign_inplace(var_50, var_259, var_264, var_263);
        // V[i, 1] = tmp_v                                                                    <L 567>
        wp::assign_inplace(var_50, var_259, var_265, var_261);
        // tmp_v = V[i, 0]                                                                    <L 565>
        var_268 = wp::extract(var_50, var_266, var_267);
        // V[i, 0] = V[i, 1]                                                                  <L 566>
        var_270 = wp::extract(var_50, var_266, var_269);
        wp::assign_inplace(var_50, var_266, var_271, var_270);
        // V[i, 1] = tmp_v                                                                    <L 567>
        wp::assign_inplace(var_50, var_266, var_272, var_268);
    }
    var_273 = wp::where(var_245, var_266, var_238);
    var_274 = wp::where(var_245, var_247, var_239);
    var_275 = wp::where(var_245, var_268, var_240);
    // return eigval, V                                                                       <L 569>
    ret_0 = var_172;
    ret_1 = var_50;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:72
static wp::quat_t<wp::float32> mat33_to_quat_polar_0(
    wp::mat_t<3, 3, wp::float32> var_F)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    const wp::float32 var_1 = 0.0;
    const wp::float32 var_2 = 0.0;
    const wp::float32 var_3 = 1.0;
    wp::quat_t<wp::float32> var_4;
    const wp::int32 var_5 = 50;
    wp::range_t var_6;
    wp::int32 var_7;
    wp::mat_t<3, 3, wp::float32> var_8;
    wp::mat_t<3, 3, wp::float32> var_9;
    const wp::int32 var_10 = 0;
    wp::vec_t<3, wp::float32> var_11;
    const wp::int32 var_12 = 1;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<3, wp::float32> var_15;
    wp::mat_t<3, 3, wp::float32> var_16;
    const wp::int32 var_17 = 0;
    wp::vec_t<3, wp::float32> var_18;
    const wp::int32 var_19 = 1;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32> var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::float32 var_34 = 1e-10;
    wp::float32 var_35;
    wp::vec_t<3, wp::float32> var_36;
    wp::float32 var_37;
    const wp::float32 var_38 = 1e-06;
    bool var_39;
    wp::mat_t<3, 3, wp::float32> var_40;
    const wp::float32 var_41 = 0.5;
    wp::mat_t<3, 3, wp::float32> var_42;
    wp::mat_t<3, 3, wp::float32> var_43;
    wp::mat_t<3, 3, wp::float32> var_44;
    const wp::int32 var_45 = 1;
    const wp::int32 var_46 = 1;
    wp::float32 var_47;
    const wp::int32 var_48 = 2;
    const wp::int32 var_49 = 2;
    wp::float32 var_50;
    wp::float32 var_51;
    const wp::int32 var_52 = 0;
    const wp::int32 var_53 = 0;
    wp::float32 var_54;
    const wp::int32 var_55 = 2;
    const wp::int32 var_56 = 2;
    wp::float32 var_57;
    wp::float32 var_58;
    const wp::int32 var_59 = 0;
    const wp::int32 var_60 = 0;
    wp::float32 var_61;
    const wp::int32 var_62 = 1;
    const wp::int32 var_63 = 1;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 1;
    const wp::int32 var_68 = 2;
    wp::float32 var_69;
    const wp::int32 var_70 = 1;
    const wp::int32 var_71 = 2;
    wp::float32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    wp::float32 var_75;
    const wp::int32 var_76 = 0;
    const wp::int32 var_77 = 1;
    wp::float32 var_78;
    const wp::int32 var_79 = 0;
    const wp::int32 var_80 = 1;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32 var_84;
    const wp::int32 var_85 = 0;
    const wp::int32 var_86 = 2;
    wp::float32 var_87;
    const wp::int32 var_88 = 0;
    const wp::int32 var_89 = 2;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float32 var_92;
    wp::float32 var_93;
    const wp::float32 var_94 = 2.0;
    const wp::int32 var_95 = 0;
    const wp::int32 var_96 = 1;
    wp::float32 var_97;
    wp::float32 var_98;
    const wp::int32 var_99 = 0;
    const wp::int32 var_100 = 2;
    wp::float32 var_101;
    wp::float32 var_102;
    const wp::int32 var_103 = 1;
    const wp::int32 var_104 = 2;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    const wp::int32 var_108 = 0;
    const wp::int32 var_109 = 0;
    wp::float32 var_110;
    wp::float32 var_111;
    const wp::int32 var_112 = 1;
    const wp::int32 var_113 = 1;
    wp::float32 var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    const wp::int32 var_117 = 2;
    const wp::int32 var_118 = 2;
    wp::float32 var_119;
    wp::float32 var_120;
    wp::float32 var_121;
    const wp::float32 var_122 = 1e-15;
    wp::float32 var_123;
    const wp::float32 var_124 = 1e-06;
    wp::float32 var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    bool var_128;
    bool var_129;
    wp::float32 var_130;
    const wp::int32 var_131 = 0;
    const wp::int32 var_132 = 1;
    wp::float32 var_133;
    const wp::int32 var_134 = 0;
    const wp::int32 var_135 = 1;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::float32 var_138;
    bool var_139;
    bool var_140;
    wp::vec_t<3, wp::float32> var_141;
    wp::mat_t<3, 3, wp::float32> var_142;
    const wp::int32 var_143 = 0;
    wp::float32 var_144;
    const wp::float32 var_145 = 1e-06;
    wp::float32 var_146;
    wp::float32 var_147;
    wp::float32 var_148;
    wp::float32 var_149;
    wp::float32 var_150;
    wp::float32 var_151;
    bool var_152;
    wp::slice_t var_153;
    const wp::int32 var_154 = 0;
    const wp::int32 var_155 = 3;
    const wp::int32 var_156 = 1;
    const wp::int32 var_157 = 0;
    wp::vec_t<3, wp::float32> var_158;
    wp::vec_t<3, wp::float32> var_159;
    wp::vec_t<3, wp::float32> var_160;
    const wp::int32 var_161 = 0;
    wp::float32 var_162;
    const wp::int32 var_163 = 1;
    wp::float32 var_164;
    const wp::int32 var_165 = 2;
    wp::float32 var_166;
    const wp::float32 var_167 = 0.0;
    wp::quat_t<wp::float32> var_168;
    wp::quat_t<wp::float32> var_169;
    wp::quat_t<wp::float32> var_170;
    wp::vec_t<3, wp::float32> var_171;
    const wp::float32 var_172 = 0.5;
    wp::float32 var_173;
    const wp::int32 var_174 = 0;
    wp::float32 var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    const wp::int32 var_178 = 1;
    wp::float32 var_179;
    wp::float32 var_180;
    wp::float32 var_181;
    const wp::int32 var_182 = 2;
    wp::float32 var_183;
    wp::float32 var_184;
    wp::float32 var_185;
    wp::float32 var_186;
    wp::quat_t<wp::float32> var_187;
    wp::quat_t<wp::float32> var_188;
    wp::quat_t<wp::float32> var_189;
    //---------
    // forward
    // def mat33_to_quat_polar(F: wp.mat33) -> wp.quat:                                       <L 73>
    // cell_quat = wp.quat(0.0, 0.0, 0.0, 1.0)                                                <L 74>
    var_4 = wp::quat_t<wp::float32>(var_0, var_1, var_2, var_3);
    // for _iter in range(50):                                                                <L 75>
    var_6 = wp::range(var_5);
    start_for_0:;
        if (iter_cmp(var_6) == 0) goto end_for_0;
        var_7 = wp::iter_next(var_6);
        // rot = wp.quat_to_matrix(cell_quat)                                                 <L 76>
        var_8 = wp::quat_to_matrix(var_4);
        // rot_t = wp.transpose(rot)                                                          <L 77>
        var_9 = wp::transpose(var_8);
        // col1_rot = rot_t[0]                                                                <L 78>
        var_11 = wp::extract(var_9, var_10);
        // col2_rot = rot_t[1]                                                                <L 79>
        var_13 = wp::extract(var_9, var_12);
        // col3_rot = rot_t[2]                                                                <L 80>
        var_15 = wp::extract(var_9, var_14);
        // F_t = wp.transpose(F)                                                              <L 81>
        var_16 = wp::transpose(var_F);
        // col1_mat = F_t[0]                                                                  <L 82>
        var_18 = wp::extract(var_16, var_17);
        // col2_mat = F_t[1]                                                                  <L 83>
        var_20 = wp::extract(var_16, var_19);
        // col3_mat = F_t[2]                                                                  <L 84>
        var_22 = wp::extract(var_16, var_21);
        // omega = wp.cross(col1_rot, col1_mat) + wp.cross(col2_rot, col2_mat) + wp.cross(col3_rot, col3_mat)       <L 86>
        var_23 = wp::cross(var_11, var_18);
        var_24 = wp::cross(var_13, var_20);
        var_25 = wp::add(var_23, var_24);
        var_26 = wp::cross(var_15, var_22);
        var_27 = wp::add(var_25, var_26);
        // trace = wp.dot(col1_rot, col1_mat) + wp.dot(col2_rot, col2_mat) + wp.dot(col3_rot, col3_mat)       <L 87>
        var_28 = wp::dot(var_11, var_18);
        var_29 = wp::dot(var_13, var_20);
        var_30 = wp::add(var_28, var_29);
        var_31 = wp::dot(var_15, var_22);
        var_32 = wp::add(var_30, var_31);
        // denom = wp.abs(trace) + 1.0e-10                                                    <L 88>
        var_33 = wp::abs(var_32);
        var_35 = wp::add(var_33, var_34);
        // omega = omega / denom                                                              <L 89>
        var_36 = wp::div(var_27, var_35);
        // w = wp.length(omega)                                                               <L 91>
        var_37 = wp::length(var_36);
        // if w < 1.0e-6:                                                                     <L 92>
        var_39 = (var_37 < var_38);
        if (var_39) {
            // R_t_F = rot_t @ F                                                              <L 93>
            var_40 = wp::mul(var_9, var_F);
            // sym = 0.5 * (R_t_F + wp.transpose(R_t_F))                                      <L 94>
            var_42 = wp::transpose(var_40);
            var_43 = wp::add(var_40, var_42);
            var_44 = wp::mul(var_41, var_43);
            // T00 = sym[1, 1] + sym[2, 2]                                                    <L 97>
            var_47 = wp::extract(var_44, var_45, var_46);
            var_50 = wp::extract(var_44, var_48, var_49);
            var_51 = wp::add(var_47, var_50);
            // T11 = sym[0, 0] + sym[2, 2]                                                    <L 98>
            var_54 = wp::extract(var_44, var_52, var_53);
            var_57 = wp::extract(var_44, var_55, var_56);
            var_58 = wp::add(var_54, var_57);
            // T22 = sym[0, 0] + sym[1, 1]                                                    <L 99>
            var_61 = wp::extract(var_44, var_59, var_60);
            var_64 = wp::extract(var_44, var_62, var_63);
            var_65 = wp::add(var_61, var_64);
            // detT = (                                                                       <L 100>
            // T00 * (T11 * T22 - sym[1, 2] * sym[1, 2])                                      <L 101>
            var_66 = wp::mul(var_58, var_65);
            var_69 = wp::extract(var_44, var_67, var_68);
            var_72 = wp::extract(var_44, var_70, var_71);
            var_73 = wp::mul(var_69, var_72);
            var_74 = wp::sub(var_66, var_73);
            var_75 = wp::mul(var_51, var_74);
            // - sym[0, 1] * sym[0, 1] * T22                                                  <L 102>
            var_78 = wp::extract(var_44, var_76, var_77);
            var_81 = wp::extract(var_44, var_79, var_80);
            var_82 = wp::mul(var_78, var_81);
            var_83 = wp::mul(var_82, var_65);
            var_84 = wp::sub(var_75, var_83);
            // - sym[0, 2] * sym[0, 2] * T11                                                  <L 103>
            var_87 = wp::extract(var_44, var_85, var_86);
            var_90 = wp::extract(var_44, var_88, var_89);
            var_91 = wp::mul(var_87, var_90);
            var_92 = wp::mul(var_91, var_58);
            var_93 = wp::sub(var_84, var_92);
            // - 2.0 * sym[0, 1] * sym[0, 2] * sym[1, 2]                                      <L 104>
            var_97 = wp::extract(var_44, var_95, var_96);
            var_98 = wp::mul(var_94, var_97);
            var_101 = wp::extract(var_44, var_99, var_100);
            var_102 = wp::mul(var_98, var_101);
            var_105 = wp::extract(var_44, var_103, var_104);
            var_106 = wp::mul(var_102, var_105);
            var_107 = wp::sub(var_93, var_106);
            // scale = wp.abs(sym[0, 0]) + wp.abs(sym[1, 1]) + wp.abs(sym[2, 2]) + MJ_MINVAL       <L 106>
            var_110 = wp::extract(var_44, var_108, var_109);
            var_111 = wp::abs(var_110);
            var_114 = wp::extract(var_44, var_112, var_113);
            var_115 = wp::abs(var_114);
            var_116 = wp::add(var_111, var_115);
            var_119 = wp::extract(var_44, var_117, var_118);
            var_120 = wp::abs(var_119);
            var_121 = wp::add(var_116, var_120);
            var_123 = wp::add(var_121, var_122);
            // tol = 1.0e-6 * scale                                                           <L 107>
            var_125 = wp::mul(var_124, var_123);
            // tol2 = tol * scale                                                             <L 108>
            var_126 = wp::mul(var_125, var_123);
            // tol3 = tol2 * scale                                                            <L 109>
            var_127 = wp::mul(var_126, var_123);
            // if T00 > tol and (T00 * T11 - sym[0, 1] * sym[0, 1]) > tol2 and detT > tol3:       <L 110>
            var_129 = (var_51 > var_125);
            var_128 = var_129;
            if (var_128) {
                var_130 = wp::mul(var_51, var_58);
                var_133 = wp::extract(var_44, var_131, var_132);
                var_136 = wp::extract(var_44, var_134, var_135);
                var_137 = wp::mul(var_133, var_136);
                var_138 = wp::sub(var_130, var_137);
                var_139 = (var_138 > var_126);
                var_128 = var_128 && var_139;
            }
            if (var_128) {
                var_140 = (var_107 > var_127);
                var_128 = var_128 && var_140;
            }
            if (var_128) {
                // break                                                                      <L 111>
                goto end_for_0;
            }
            // eigval, eigvec = math.eig3(sym)                                                <L 113>
            eig3_0(var_44, var_141, var_142);
            // lambda_max = eigval[0]                                                         <L 114>
            var_144 = wp::extract(var_141, var_143);
            // tol = 1.0e-6 * (wp.abs(lambda_max) + wp.abs(trace) + MJ_MINVAL)                <L 115>
            var_146 = wp::abs(var_144);
            var_147 = wp::abs(var_32);
            var_148 = wp::add(var_146, var_147);
            var_149 = wp::add(var_148, var_122);
            var_150 = wp::mul(var_145, var_149);
            // if lambda_max <= trace + tol:                                                  <L 116>
            var_151 = wp::add(var_32, var_150);
            var_152 = (var_144 <= var_151);
            if (var_152) {
                // break                                                                      <L 117>
                goto end_for_0;
            }
            // v_max = eigvec[:, 0]                                                           <L 121>
            var_153 = wp::slice_t(var_154, var_155, var_156);
            var_158 = wp::extract<3>(var_142, var_153, var_157);
            // axis = wp.normalize(rot @ v_max)                                               <L 122>
            var_159 = wp::mul(var_8, var_158);
            var_160 = wp::normalize(var_159);
            // qflip = wp.quat(axis[0], axis[1], axis[2], 0.0)                                <L 123>
            var_162 = wp::extract(var_160, var_161);
            var_164 = wp::extract(var_160, var_163);
            var_166 = wp::extract(var_160, var_165);
            var_168 = wp::quat_t<wp::float32>(var_162, var_164, var_166, var_167);
            // cell_quat = wp.normalize(qflip * cell_quat)                                    <L 124>
            var_169 = wp::mul(var_168, var_4);
            var_170 = wp::normalize(var_169);
            // continue                                                                       <L 125>
            wp::assign(var_4, var_170);
            goto start_for_0;
        }
        // axis = omega / w                                                                   <L 127>
        var_171 = wp::div(var_36, var_37);
        // half_w = 0.5 * w                                                                   <L 128>
        var_173 = wp::mul(var_172, var_37);
        // qrot = wp.quat(                                                                    <L 129>
        // axis[0] * wp.sin(half_w),                                                          <L 130>
        var_175 = wp::extract(var_171, var_174);
        var_176 = wp::sin(var_173);
        var_177 = wp::mul(var_175, var_176);
        // axis[1] * wp.sin(half_w),                                                          <L 131>
        var_179 = wp::extract(var_171, var_178);
        var_180 = wp::sin(var_173);
        var_181 = wp::mul(var_179, var_180);
        // axis[2] * wp.sin(half_w),                                                          <L 132>
        var_183 = wp::extract(var_171, var_182);
        var_184 = wp::sin(var_173);
        var_185 = wp::mul(var_183, var_184);
        // wp.cos(half_w),                                                                    <L 133>
        var_186 = wp::cos(var_173);
        var_187 = wp::quat_t<wp::float32>(var_177, var_181, var_185, var_186);
        // cell_quat = wp.normalize(qrot * cell_quat)                                         <L 135>
        var_188 = wp::mul(var_187, var_4);
        var_189 = wp::normalize(var_188);
        wp::assign(var_4, var_189);
        goto start_for_0;
    end_for_0:;
    // return cell_quat                                                                       <L 136>
    return var_4;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:52
static wp::quat_t<wp::float32> axis_angle_to_quat_0(
    wp::vec_t<3, wp::float32> var_axis,
    wp::float32 var_angle)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.5;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::float32 var_3 = 0.5;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::vec_t<3, wp::float32> var_6;
    const wp::int32 var_7 = 0;
    wp::float32 var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    const wp::int32 var_11 = 2;
    wp::float32 var_12;
    wp::quat_t<wp::float32> var_13;
    //---------
    // forward
    // def axis_angle_to_quat(axis: wp.vec3, angle: float) -> wp.quat:                        <L 53>
    // s, c = wp.sin(angle * 0.5), wp.cos(angle * 0.5)                                        <L 54>
    var_1 = wp::mul(var_angle, var_0);
    var_2 = wp::sin(var_1);
    var_4 = wp::mul(var_angle, var_3);
    var_5 = wp::cos(var_4);
    // axis = axis * s                                                                        <L 55>
    var_6 = wp::mul(var_axis, var_2);
    // return wp.quat(c, axis[0], axis[1], axis[2])                                           <L 56>
    var_8 = wp::extract(var_6, var_7);
    var_10 = wp::extract(var_6, var_9);
    var_12 = wp::extract(var_6, var_11);
    var_13 = wp::quat_t<wp::float32>(var_5, var_8, var_10, var_12);
    return var_13;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:1162
static wp::float32 tendon_armature_total_0(
    wp::array_t<wp::int32> var_tendon_actuatorid,
    wp::array_t<wp::float32> var_tendon_armature,
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_tenid)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 18;
    const wp::int32 var_1 = 18;
    wp::int32* var_2;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 0;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::int32 var_10;
    wp::float32* var_11;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    //---------
    // forward
    // def tendon_armature_total(                                                             <L 1163>
    // armature = actuator_target_armature(                                                   <L 1176>
    // actuator_trntype, actuator_trnid, actuator_armature, actuator_gear, worldid, ObjType.TENDON, tenid, tendon_actuatorid[tenid]       <L 1177>
    var_2 = wp::address(var_tendon_actuatorid, var_tenid);
    var_5 = wp::load(var_2, var_tendon_actuatorid, var_4);
    var_3 = actuator_target_armature_0(var_actuator_trntype, var_actuator_trnid, var_actuator_armature, var_actuator_gear, var_worldid, var_1, var_tenid, var_5);
    // return tendon_armature[worldid % tendon_armature.shape[0], tenid] + armature           <L 1179>
    var_6 = &(var_tendon_armature.shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    var_10 = wp::mod(var_worldid, var_8);
    var_11 = wp::address(var_tendon_armature, var_10, var_tenid);
    var_14 = wp::load(var_11, var_tendon_armature, var_13);
    var_12 = wp::add(var_14, var_3);
    return var_12;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:2623
static void _accumulate_jac_dot_chain_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_jnt_type,
    wp::array_t<wp::int32> var_jnt_dofadr,
    wp::array_t<wp::int32> var_dof_jntid,
    wp::array_t<wp::int32> var_ten_J_colind,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_dot_in,
    wp::vec_t<3, wp::float32> var_offset,
    wp::vec_t<3, wp::float32> var_pvel_lin,
    wp::vec_t<3, wp::float32> var_dpnt,
    wp::vec_t<3, wp::float32> var_dvel,
    wp::int32 var_bodyid,
    wp::int32 var_rowadr,
    wp::int32 var_rownnz,
    wp::float32 var_scale,
    wp::int32 var_worldid,
    wp::array_t<wp::float32> var_ten_Jdot_out)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    wp::int32 var_1;
    wp::int32 var_2;
    const wp::int32 var_3 = 0;
    bool var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    const wp::int32 var_7 = 1;
    wp::int32 var_8;
    wp::int32* var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    wp::range_t var_13;
    wp::int32 var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    wp::int32 var_18;
    const wp::int32 var_19 = 0;
    bool var_20;
    wp::int32 var_21;
    wp::int32* var_22;
    bool var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    wp::int32 var_27;
    bool var_28;
    const wp::int32 var_29 = 0;
    bool var_30;
    wp::int32* var_31;
    bool var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::vec_t<6, wp::float32>* var_35;
    wp::vec_t<6, wp::float32> var_36;
    const wp::int32 var_37 = 2;
    wp::vec_t<6, wp::float32> var_38;
    wp::vec_t<3, wp::float32> var_39;
    wp::vec_t<3, wp::float32> var_40;
    wp::vec_t<6, wp::float32>* var_41;
    wp::vec_t<6, wp::float32> var_42;
    const wp::int32 var_43 = 2;
    wp::vec_t<6, wp::float32> var_44;
    wp::int32* var_45;
    wp::int32 var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    wp::int32* var_49;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::int32* var_53;
    wp::int32 var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    bool var_57;
    const wp::int32 var_58 = 1;
    bool var_59;
    bool var_60;
    const wp::int32 var_61 = 0;
    bool var_62;
    const wp::int32 var_63 = 3;
    wp::int32 var_64;
    bool var_65;
    wp::vec_t<6, wp::float32>* var_66;
    wp::vec_t<6, wp::float32> var_67;
    const wp::int32 var_68 = 2;
    wp::vec_t<6, wp::float32> var_69;
    wp::vec_t<6, wp::float32> var_70;
    wp::vec_t<3, wp::float32> var_71;
    wp::vec_t<3, wp::float32> var_72;
    wp::vec_t<3, wp::float32> var_73;
    wp::vec_t<3, wp::float32> var_74;
    wp::vec_t<3, wp::float32> var_75;
    wp::vec_t<3, wp::float32> var_76;
    wp::vec_t<3, wp::float32> var_77;
    wp::vec_t<3, wp::float32> var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    const wp::float32 var_83 = 0.0;
    bool var_84;
    wp::float32 var_85;
    wp::int32* var_86;
    wp::int32 var_87;
    const wp::int32 var_88 = 1;
    wp::int32 var_89;
    //---------
    // forward
    // def _accumulate_jac_dot_chain(                                                         <L 2624>
    // ptr = rownnz - 1                                                                       <L 2651>
    var_1 = wp::sub(var_rownnz, var_0);
    // bid = bodyid                                                                           <L 2652>
    var_2 = wp::copy(var_bodyid);
    // while bid > 0:                                                                         <L 2653>
    start_while_0:;
    var_4 = (var_2 > var_3);
    if ((var_4) == false) goto end_while_0;
        // bdofadr = body_dofadr[bid]                                                         <L 2654>
        var_5 = wp::address(var_body_dofadr, var_2);
        var_8 = wp::load(var_5, var_body_dofadr, var_7);
        var_6 = wp::copy(var_8);
        // bdofnum = body_dofnum[bid]                                                         <L 2655>
        var_9 = wp::address(var_body_dofnum, var_2);
        var_12 = wp::load(var_9, var_body_dofnum, var_11);
        var_10 = wp::copy(var_12);
        // for k_rev in range(bdofnum):                                                       <L 2657>
        var_13 = wp::range(var_10);
        start_for_2:;
            if (iter_cmp(var_13) == 0) goto end_for_2;
            var_14 = wp::iter_next(var_13);
            // dof = bdofadr + bdofnum - 1 - k_rev                                            <L 2658>
            var_15 = wp::add(var_6, var_10);
            var_17 = wp::sub(var_15, var_16);
            var_18 = wp::sub(var_17, var_14);
            // while ptr >= 0:                                                                <L 2660>
            start_while_4:;
            var_20 = (var_1 >= var_19);
            if ((var_20) == false) goto end_while_4;
                // sparseid = rowadr + ptr                                                    <L 2661>
                var_21 = wp::add(var_rowadr, var_1);
                // if ten_J_colind[sparseid] <= dof:                                          <L 2662>
                var_22 = wp::address(var_ten_J_colind, var_21);
                var_25 = wp::load(var_22, var_ten_J_colind, var_24);
                var_23 = (var_25 <= var_18);
                if (var_23) {
                    // break                                                                  <L 2663>
                    goto end_while_4;
                }
                // ptr -= 1                                                                   <L 2664>
                var_27 = wp::sub(var_1, var_26);
                wp::assign(var_1, var_27);
    goto start_while_4;
    end_while_4:;
            // if ptr >= 0 and ten_J_colind[sparseid] == dof:                                 <L 2665>
            var_30 = (var_1 >= var_29);
            var_28 = var_30;
            if (var_28) {
                var_31 = wp::address(var_ten_J_colind, var_21);
                var_34 = wp::load(var_31, var_ten_J_colind, var_33);
                var_32 = (var_34 == var_18);
                var_28 = var_28 && var_32;
            }
            if (var_28) {
                // cdof = cdof_in[worldid, dof]                                               <L 2666>
                var_35 = wp::address(var_cdof_in, var_worldid, var_18);
                var_38 = wp::load(var_35, var_cdof_in, var_37);
                var_36 = wp::copy(var_38);
                // cdof_ang = wp.spatial_top(cdof)                                            <L 2667>
                var_39 = wp::spatial_top(var_36);
                // cdof_lin = wp.spatial_bottom(cdof)                                         <L 2668>
                var_40 = wp::spatial_bottom(var_36);
                // cdof_dot = cdof_dot_in[worldid, dof]                                       <L 2669>
                var_41 = wp::address(var_cdof_dot_in, var_worldid, var_18);
                var_44 = wp::load(var_41, var_cdof_dot_in, var_43);
                var_42 = wp::copy(var_44);
                // dofjntid = dof_jntid[dof]                                                  <L 2672>
                var_45 = wp::address(var_dof_jntid, var_18);
                var_48 = wp::load(var_45, var_dof_jntid, var_47);
                var_46 = wp::copy(var_48);
                // jnttype = jnt_type[dofjntid]                                               <L 2673>
                var_49 = wp::address(var_jnt_type, var_46);
                var_52 = wp::load(var_49, var_jnt_type, var_51);
                var_50 = wp::copy(var_52);
                // jntdofadr = jnt_dofadr[dofjntid]                                           <L 2674>
                var_53 = wp::address(var_jnt_dofadr, var_46);
                var_56 = wp::load(var_53, var_jnt_dofadr, var_55);
                var_54 = wp::copy(var_56);
                // if (jnttype == JointType.BALL) or ((jnttype == JointType.FREE) and dof >= jntdofadr + 3):       <L 2675>
                var_59 = (var_50 == var_58);
                var_57 = var_59;
                if (!var_57) {
                    var_62 = (var_50 == var_61);
                    var_60 = var_62;
                    if (var_60) {
                        var_64 = wp::add(var_54, var_63);
                        var_65 = (var_18 >= var_64);
                        var_60 = var_60 && var_65;
                    }
                    var_57 = var_57 || var_60;
                }
                if (var_57) {
                    // cdof_dot = math.motion_cross(cvel_in[worldid, bid], cdof)              <L 2676>
                    var_66 = wp::address(var_cvel_in, var_worldid, var_2);
                    var_69 = wp::load(var_66, var_cvel_in, var_68);
                    var_67 = motion_cross_0(var_69, var_36);
                }
                var_70 = wp::where(var_57, var_67, var_42);
                // cdof_dot_ang = wp.spatial_top(cdof_dot)                                    <L 2678>
                var_71 = wp::spatial_top(var_70);
                // cdof_dot_lin = wp.spatial_bottom(cdof_dot)                                 <L 2679>
                var_72 = wp::spatial_bottom(var_70);
                // jacp_dot = cdof_dot_lin + wp.cross(cdof_dot_ang, offset) + wp.cross(cdof_ang, pvel_lin)       <L 2682>
                var_73 = wp::cross(var_71, var_offset);
                var_74 = wp::add(var_72, var_73);
                var_75 = wp::cross(var_39, var_pvel_lin);
                var_76 = wp::add(var_74, var_75);
                // jacp = cdof_lin + wp.cross(cdof_ang, offset)                               <L 2685>
                var_77 = wp::cross(var_39, var_offset);
                var_78 = wp::add(var_40, var_77);
                // Jdot = (wp.dot(jacp_dot, dpnt) + wp.dot(jacp, dvel)) * scale               <L 2688>
                var_79 = wp::dot(var_76, var_dpnt);
                var_80 = wp::dot(var_78, var_dvel);
                var_81 = wp::add(var_79, var_80);
                var_82 = wp::mul(var_81, var_scale);
                // if Jdot != 0.0:                                                            <L 2689>
                var_84 = (var_82 != var_83);
                if (var_84) {
                    // ten_Jdot_out[worldid, sparseid] += Jdot                                <L 2690>
                    var_85 = wp::atomic_add(var_ten_Jdot_out, var_worldid, var_21, var_82);
                }
            }
            goto start_for_2;
        end_for_2:;
        // bid = body_parentid[bid]                                                           <L 2691>
        var_86 = wp::address(var_body_parentid, var_2);
        var_89 = wp::load(var_86, var_body_parentid, var_88);
        var_87 = wp::copy(var_89);
        wp::assign(var_2, var_87);
    goto start_while_0;
    end_while_0:;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:3865
static void _solve_LD_sparse_copy_fn_0(
    wp::array_t<wp::int32> var_qLD_block_adr,
    wp::array_t<wp::float32> var_y_in,
    wp::int32 var_worldid,
    wp::int32 var_dofid,
    wp::array_t<wp::float32> var_x_out)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = -1;
    bool var_2;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    wp::float32* var_5;
    wp::float32 var_6;
    const wp::int32 var_7 = 2;
    wp::float32 var_8;
    //---------
    // forward
    // def _solve_LD_sparse_copy_fn(                                                          <L 3866>
    // if qLD_block_adr[dofid] == Q_LD_BLOCK_SPARSE:                                          <L 3876>
    var_0 = wp::address(var_qLD_block_adr, var_dofid);
    var_4 = wp::load(var_0, var_qLD_block_adr, var_3);
    var_2 = (var_4 == var_1);
    if (var_2) {
        // x_out[worldid, dofid] = y_in[worldid, dofid]                                       <L 3877>
        var_5 = wp::address(var_y_in, var_worldid, var_dofid);
        var_8 = wp::load(var_5, var_y_in, var_7);
        var_6 = wp::copy(var_8);
        wp::array_store(var_x_out, var_worldid, var_dofid, var_6);
    }
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1176
static wp::vec_t<6, wp::float32> transform_force_0(
    wp::vec_t<3, wp::float32> var_force,
    wp::vec_t<3, wp::float32> var_torque,
    wp::vec_t<3, wp::float32> var_offset)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<6, wp::float32> var_2;
    //---------
    // forward
    // def transform_force(force: wp.vec3, torque: wp.vec3, offset: wp.vec3) -> wp.spatial_vector:       <L 1177>
    // return wp.spatial_vector(torque - wp.cross(offset, force), force)                      <L 1178>
    var_0 = wp::cross(var_offset, var_force);
    var_1 = wp::sub(var_torque, var_0);
    var_2 = wp::vec_t<6, wp::float32>(var_1, var_force);
    return var_2;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1181
static wp::vec_t<6, wp::float32> transform_force_1(
    wp::vec_t<6, wp::float32> var_frc,
    wp::vec_t<3, wp::float32> var_offset)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<6, wp::float32> var_2;
    //---------
    // forward
    // def transform_force(frc: wp.spatial_vector, offset: wp.vec3) -> wp.spatial_vector:       <L 1182>
    // force = wp.spatial_top(frc)                                                            <L 1183>
    var_0 = wp::spatial_top(var_frc);
    // torque = wp.spatial_bottom(frc)                                                        <L 1184>
    var_1 = wp::spatial_bottom(var_frc);
    // return transform_force(force, torque, offset)                                          <L 1185>
    var_2 = transform_force_0(var_0, var_1, var_offset);
    return var_2;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:629
static void _rod_body_pose0_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_pos,
    wp::array_t<wp::quat_t<wp::float32>> var_body_quat,
    wp::int32 var_worldid,
    wp::int32 var_bodyid,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::quat_t<wp::float32> & ret_1)
{
    //---------
    // primal vars
    wp::shape_t* var_0;
    const wp::int32 var_1 = 0;
    wp::int32 var_2;
    wp::shape_t var_3;
    wp::int32 var_4;
    wp::shape_t* var_5;
    const wp::int32 var_6 = 0;
    wp::int32 var_7;
    wp::shape_t var_8;
    wp::int32 var_9;
    const wp::float32 var_10 = 0.0;
    wp::vec_t<3, wp::float32> var_11;
    const wp::float32 var_12 = 1.0;
    const wp::float32 var_13 = 0.0;
    const wp::float32 var_14 = 0.0;
    const wp::float32 var_15 = 0.0;
    wp::quat_t<wp::float32> var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 0;
    bool var_19;
    wp::quat_t<wp::float32>* var_20;
    wp::quat_t<wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::quat_t<wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32>* var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 2;
    wp::vec_t<3, wp::float32> var_28;
    wp::quat_t<wp::float32> var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    //---------
    // forward
    // def _rod_body_pose0(                                                                   <L 630>
    // pos_id = worldid % body_pos.shape[0]                                                   <L 640>
    var_0 = &(var_body_pos.shape);
    var_3 = wp::load(var_0);
    var_2 = wp::extract(var_3, var_1);
    var_4 = wp::mod(var_worldid, var_2);
    // quat_id = worldid % body_quat.shape[0]                                                 <L 641>
    var_5 = &(var_body_quat.shape);
    var_8 = wp::load(var_5);
    var_7 = wp::extract(var_8, var_6);
    var_9 = wp::mod(var_worldid, var_7);
    // pos = wp.vec3(0.0)                                                                     <L 642>
    var_11 = wp::vec_t<3, wp::float32>(var_10);
    // quat = wp.quat(1.0, 0.0, 0.0, 0.0)                                                     <L 643>
    var_16 = wp::quat_t<wp::float32>(var_12, var_13, var_14, var_15);
    // cur = bodyid                                                                           <L 644>
    var_17 = wp::copy(var_bodyid);
    // while cur > 0:                                                                         <L 645>
    start_while_0:;
    var_19 = (var_17 > var_18);
    if ((var_19) == false) goto end_while_0;
        // q = body_quat[quat_id, cur]                                                        <L 646>
        var_20 = wp::address(var_body_quat, var_9, var_17);
        var_23 = wp::load(var_20, var_body_quat, var_22);
        var_21 = wp::copy(var_23);
        // pos = math.rot_vec_quat(pos, q) + body_pos[pos_id, cur]                            <L 647>
        var_24 = rot_vec_quat_0(var_11, var_21);
        var_25 = wp::address(var_body_pos, var_4, var_17);
        var_28 = wp::load(var_25, var_body_pos, var_27);
        var_26 = wp::add(var_24, var_28);
        // quat = math.mul_quat(q, quat)                                                      <L 648>
        var_29 = mul_quat_0(var_21, var_16);
        // cur = body_parentid[cur]                                                           <L 649>
        var_30 = wp::address(var_body_parentid, var_17);
        var_33 = wp::load(var_30, var_body_parentid, var_32);
        var_31 = wp::copy(var_33);
        wp::assign(var_11, var_26);
        wp::assign(var_16, var_29);
        wp::assign(var_17, var_31);
    goto start_while_0;
    end_while_0:;
    // return pos, quat                                                                       <L 650>
    ret_0 = var_11;
    ret_1 = var_16;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:653
static wp::vec_t<3, wp::float32> _rod_vert_pos0_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_pos,
    wp::array_t<wp::quat_t<wp::float32>> var_body_quat,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_vert,
    wp::int32 var_worldid,
    wp::int32 var_vertid)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::quat_t<wp::float32> var_2;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    wp::vec_t<3, wp::float32>* var_5;
    wp::vec_t<3, wp::float32> var_6;
    const wp::int32 var_7 = 1;
    wp::vec_t<3, wp::float32> var_8;
    wp::vec_t<3, wp::float32> var_9;
    //---------
    // forward
    // def _rod_vert_pos0(                                                                    <L 654>
    // pos, quat = _rod_body_pose0(body_parentid, body_pos, body_quat, worldid, flex_vertbodyid[vertid])       <L 666>
    var_0 = wp::address(var_flex_vertbodyid, var_vertid);
    var_4 = wp::load(var_0, var_flex_vertbodyid, var_3);
    _rod_body_pose0_0(var_body_parentid, var_body_pos, var_body_quat, var_worldid, var_4, var_1, var_2);
    // return pos + math.rot_vec_quat(flex_vert[vertid], quat)                                <L 667>
    var_5 = wp::address(var_flex_vert, var_vertid);
    var_8 = wp::load(var_5, var_flex_vert, var_7);
    var_6 = rot_vec_quat_0(var_8, var_2);
    var_9 = wp::add(var_1, var_6);
    return var_9;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:205
static void rod_parallel_transport_0(
    wp::vec_t<3, wp::float32> var_t_from,
    wp::vec_t<3, wp::float32> var_t_to,
    wp::vec_t<3, wp::float32> var_u_in,
    bool & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 1.0;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::float32 var_3 = 1e-15;
    bool var_4;
    const bool var_5 = false;
    const wp::float32 var_6 = 0.0;
    wp::vec_t<3, wp::float32> var_7;
    const wp::float32 var_8 = 0.0;
    wp::vec_t<3, wp::float32> var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::vec_t<3, wp::float32> var_12;
    wp::vec_t<3, wp::float32> var_13;
    wp::vec_t<3, wp::float32> var_14;
    wp::float32 var_15;
    bool var_16;
    const bool var_17 = false;
    const wp::float32 var_18 = 0.0;
    wp::vec_t<3, wp::float32> var_19;
    const wp::float32 var_20 = 0.0;
    wp::vec_t<3, wp::float32> var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    const bool var_24 = true;
    //---------
    // forward
    // def rod_parallel_transport(                                                            <L 206>
    // denom = 1.0 + wp.dot(t_from, t_to)                                                     <L 213>
    var_1 = wp::dot(var_t_from, var_t_to);
    var_2 = wp::add(var_0, var_1);
    // if denom < MJ_MINVAL:                                                                  <L 214>
    var_4 = (var_2 < var_3);
    if (var_4) {
        // return False, wp.vec3(0.0), wp.vec3(0.0)                                           <L 215>
        var_7 = wp::vec_t<3, wp::float32>(var_6);
        var_9 = wp::vec_t<3, wp::float32>(var_8);
        ret_0 = var_5;
        ret_1 = var_7;
        ret_2 = var_9;
        return;
    }
    // u_raw = u_in - (wp.dot(t_to, u_in) / denom) * (t_from + t_to)                          <L 216>
    var_10 = wp::dot(var_t_to, var_u_in);
    var_11 = wp::div(var_10, var_2);
    var_12 = wp::add(var_t_from, var_t_to);
    var_13 = wp::mul(var_11, var_12);
    var_14 = wp::sub(var_u_in, var_13);
    // nu = wp.length(u_raw)                                                                  <L 217>
    var_15 = wp::length(var_14);
    // if nu < MJ_MINVAL:                                                                     <L 218>
    var_16 = (var_15 < var_3);
    if (var_16) {
        // return False, wp.vec3(0.0), wp.vec3(0.0)                                           <L 219>
        var_19 = wp::vec_t<3, wp::float32>(var_18);
        var_21 = wp::vec_t<3, wp::float32>(var_20);
        ret_0 = var_17;
        ret_1 = var_19;
        ret_2 = var_21;
        return;
    }
    // u_out = u_raw / nu                                                                     <L 220>
    var_22 = wp::div(var_14, var_15);
    // v_out = wp.cross(t_to, u_out)                                                          <L 221>
    var_23 = wp::cross(var_t_to, var_22);
    // return True, u_out, v_out                                                              <L 222>
    ret_0 = var_24;
    ret_1 = var_22;
    ret_2 = var_23;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:3880
static void _solve_LD_sparse_diag_fn_0(
    wp::array_t<wp::int32> var_qLD_block_adr,
    wp::array_t<wp::float32> var_D_in,
    wp::array_t<wp::float32> var_x_in,
    wp::int32 var_worldid,
    wp::int32 var_dofid,
    wp::array_t<wp::float32> var_x_out)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = -1;
    bool var_2;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    wp::float32* var_5;
    wp::float32* var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 2;
    wp::float32 var_9;
    const wp::int32 var_10 = 2;
    wp::float32 var_11;
    //---------
    // forward
    // def _solve_LD_sparse_diag_fn(                                                          <L 3881>
    // if qLD_block_adr[dofid] == Q_LD_BLOCK_SPARSE:                                          <L 3892>
    var_0 = wp::address(var_qLD_block_adr, var_dofid);
    var_4 = wp::load(var_0, var_qLD_block_adr, var_3);
    var_2 = (var_4 == var_1);
    if (var_2) {
        // x_out[worldid, dofid] = x_in[worldid, dofid] * D_in[worldid, dofid]                <L 3893>
        var_5 = wp::address(var_x_in, var_worldid, var_dofid);
        var_6 = wp::address(var_D_in, var_worldid, var_dofid);
        var_9 = wp::load(var_5, var_x_in, var_8);
        var_11 = wp::load(var_6, var_D_in, var_10);
        var_7 = wp::mul(var_9, var_11);
        wp::array_store(var_x_out, var_worldid, var_dofid, var_7);
    }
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:59
static void adj_quat_to_mat_0(
    wp::quat_t<wp::float32> var_quat,
    wp::quat_t<wp::float32> & adj_quat,
    wp::mat_t<3, 3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:133
static void adj_motion_cross_0(
    wp::vec_t<6, wp::float32> var_u,
    wp::vec_t<6, wp::float32> var_v,
    wp::vec_t<6, wp::float32> & adj_u,
    wp::vec_t<6, wp::float32> & adj_v,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:120
static void adj_inert_vec_0(
    wp::vec_t<10, wp::float32> var_i,
    wp::vec_t<6, wp::float32> var_v,
    wp::vec_t<10, wp::float32> & adj_i,
    wp::vec_t<6, wp::float32> & adj_v,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:979
static void adj__actuator_target_0(
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::int32 var_objtype,
    wp::int32 var_objid,
    wp::int32 var_actuatorid,
    wp::array_t<wp::int32> & adj_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_actuator_trnid,
    wp::int32 & adj_objtype,
    wp::int32 & adj_objid,
    wp::int32 & adj_actuatorid,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:1038
static void adj_actuator_target_armature_0(
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_objtype,
    wp::int32 var_objid,
    wp::int32 var_actuatorid,
    wp::array_t<wp::int32> & adj_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_actuator_trnid,
    wp::array_t<wp::float32> & adj_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_actuator_gear,
    wp::int32 & adj_worldid,
    wp::int32 & adj_objtype,
    wp::int32 & adj_objid,
    wp::int32 & adj_actuatorid,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:1140
static void adj_dof_armature_total_0(
    wp::array_t<wp::int32> var_jnt_actuatorid,
    wp::array_t<wp::int32> var_dof_jntid,
    wp::array_t<wp::float32> var_dof_armature,
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_dofid,
    wp::array_t<wp::int32> & adj_jnt_actuatorid,
    wp::array_t<wp::int32> & adj_dof_jntid,
    wp::array_t<wp::float32> & adj_dof_armature,
    wp::array_t<wp::int32> & adj_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_actuator_trnid,
    wp::array_t<wp::float32> & adj_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_actuator_gear,
    wp::int32 & adj_worldid,
    wp::int32 & adj_dofid,
    wp::float32 & adj_ret)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1716
static void adj__phi_0(
    wp::float32 var_s,
    wp::int32 var_i,
    wp::float32 & adj_s,
    wp::int32 & adj_i,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1728
static void adj_eval_basis_trilinear_0(
    wp::vec_t<3, wp::float32> var_local,
    wp::int32 var_node_idx,
    wp::vec_t<3, wp::float32> & adj_local,
    wp::int32 & adj_node_idx,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:147
static void adj_motion_cross_force_0(
    wp::vec_t<6, wp::float32> var_v,
    wp::vec_t<6, wp::float32> var_f,
    wp::vec_t<6, wp::float32> & adj_v,
    wp::vec_t<6, wp::float32> & adj_f,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static void adj_normalize_with_norm_0(
    wp::vec_t<3, wp::float32> var_x,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::float32 & ret_1,
    wp::vec_t<3, wp::float32> & adj_x,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::float32 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1931
static void adj_get_face_metadata_0(
    wp::int32 var_cellnum_x,
    wp::int32 var_cellnum_y,
    wp::int32 var_cellnum_z,
    wp::int32 var_face_elem_idx,
    wp::int32 var_order_abs,
    wp::int32 & ret_0,
    wp::int32 & ret_1,
    wp::int32 & ret_2,
    wp::int32 & ret_3,
    wp::int32 & ret_4,
    wp::int32 & ret_5,
    wp::int32 & adj_cellnum_x,
    wp::int32 & adj_cellnum_y,
    wp::int32 & adj_cellnum_z,
    wp::int32 & adj_face_elem_idx,
    wp::int32 & adj_order_abs,
    wp::int32 & adj_ret_0,
    wp::int32 & adj_ret_1,
    wp::int32 & adj_ret_2,
    wp::int32 & adj_ret_3,
    wp::int32 & adj_ret_4,
    wp::int32 & adj_ret_5)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:481
static void adj_eig3_0(
    wp::mat_t<3, 3, wp::float32> var_A_in,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::mat_t<3, 3, wp::float32> & ret_1,
    wp::mat_t<3, 3, wp::float32> & adj_A_in,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::mat_t<3, 3, wp::float32> & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:72
static void adj_mat33_to_quat_polar_0(
    wp::mat_t<3, 3, wp::float32> var_F,
    wp::mat_t<3, 3, wp::float32> & adj_F,
    wp::quat_t<wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:52
static void adj_axis_angle_to_quat_0(
    wp::vec_t<3, wp::float32> var_axis,
    wp::float32 var_angle,
    wp::vec_t<3, wp::float32> & adj_axis,
    wp::float32 & adj_angle,
    wp::quat_t<wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:1162
static void adj_tendon_armature_total_0(
    wp::array_t<wp::int32> var_tendon_actuatorid,
    wp::array_t<wp::float32> var_tendon_armature,
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_tenid,
    wp::array_t<wp::int32> & adj_tendon_actuatorid,
    wp::array_t<wp::float32> & adj_tendon_armature,
    wp::array_t<wp::int32> & adj_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_actuator_trnid,
    wp::array_t<wp::float32> & adj_actuator_armature,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_actuator_gear,
    wp::int32 & adj_worldid,
    wp::int32 & adj_tenid,
    wp::float32 & adj_ret)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:2623
static void adj__accumulate_jac_dot_chain_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_jnt_type,
    wp::array_t<wp::int32> var_jnt_dofadr,
    wp::array_t<wp::int32> var_dof_jntid,
    wp::array_t<wp::int32> var_ten_J_colind,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_dot_in,
    wp::vec_t<3, wp::float32> var_offset,
    wp::vec_t<3, wp::float32> var_pvel_lin,
    wp::vec_t<3, wp::float32> var_dpnt,
    wp::vec_t<3, wp::float32> var_dvel,
    wp::int32 var_bodyid,
    wp::int32 var_rowadr,
    wp::int32 var_rownnz,
    wp::float32 var_scale,
    wp::int32 var_worldid,
    wp::array_t<wp::float32> var_ten_Jdot_out,
    wp::array_t<wp::int32> & adj_body_parentid,
    wp::array_t<wp::int32> & adj_body_dofnum,
    wp::array_t<wp::int32> & adj_body_dofadr,
    wp::array_t<wp::int32> & adj_jnt_type,
    wp::array_t<wp::int32> & adj_jnt_dofadr,
    wp::array_t<wp::int32> & adj_dof_jntid,
    wp::array_t<wp::int32> & adj_ten_J_colind,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_cdof_in,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_cvel_in,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_cdof_dot_in,
    wp::vec_t<3, wp::float32> & adj_offset,
    wp::vec_t<3, wp::float32> & adj_pvel_lin,
    wp::vec_t<3, wp::float32> & adj_dpnt,
    wp::vec_t<3, wp::float32> & adj_dvel,
    wp::int32 & adj_bodyid,
    wp::int32 & adj_rowadr,
    wp::int32 & adj_rownnz,
    wp::float32 & adj_scale,
    wp::int32 & adj_worldid,
    wp::array_t<wp::float32> & adj_ten_Jdot_out)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:3865
static void adj__solve_LD_sparse_copy_fn_0(
    wp::array_t<wp::int32> var_qLD_block_adr,
    wp::array_t<wp::float32> var_y_in,
    wp::int32 var_worldid,
    wp::int32 var_dofid,
    wp::array_t<wp::float32> var_x_out,
    wp::array_t<wp::int32> & adj_qLD_block_adr,
    wp::array_t<wp::float32> & adj_y_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_dofid,
    wp::array_t<wp::float32> & adj_x_out)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1176
static void adj_transform_force_0(
    wp::vec_t<3, wp::float32> var_force,
    wp::vec_t<3, wp::float32> var_torque,
    wp::vec_t<3, wp::float32> var_offset,
    wp::vec_t<3, wp::float32> & adj_force,
    wp::vec_t<3, wp::float32> & adj_torque,
    wp::vec_t<3, wp::float32> & adj_offset,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1181
static void adj_transform_force_1(
    wp::vec_t<6, wp::float32> var_frc,
    wp::vec_t<3, wp::float32> var_offset,
    wp::vec_t<6, wp::float32> & adj_frc,
    wp::vec_t<3, wp::float32> & adj_offset,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:629
static void adj__rod_body_pose0_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_pos,
    wp::array_t<wp::quat_t<wp::float32>> var_body_quat,
    wp::int32 var_worldid,
    wp::int32 var_bodyid,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::quat_t<wp::float32> & ret_1,
    wp::array_t<wp::int32> & adj_body_parentid,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_body_pos,
    wp::array_t<wp::quat_t<wp::float32>> & adj_body_quat,
    wp::int32 & adj_worldid,
    wp::int32 & adj_bodyid,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::quat_t<wp::float32> & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:653
static void adj__rod_vert_pos0_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_pos,
    wp::array_t<wp::quat_t<wp::float32>> var_body_quat,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_vert,
    wp::int32 var_worldid,
    wp::int32 var_vertid,
    wp::array_t<wp::int32> & adj_body_parentid,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_body_pos,
    wp::array_t<wp::quat_t<wp::float32>> & adj_body_quat,
    wp::array_t<wp::int32> & adj_flex_vertbodyid,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flex_vert,
    wp::int32 & adj_worldid,
    wp::int32 & adj_vertid,
    wp::vec_t<3, wp::float32> & adj_ret)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:205
static void adj_rod_parallel_transport_0(
    wp::vec_t<3, wp::float32> var_t_from,
    wp::vec_t<3, wp::float32> var_t_to,
    wp::vec_t<3, wp::float32> var_u_in,
    bool & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & adj_t_from,
    wp::vec_t<3, wp::float32> & adj_t_to,
    wp::vec_t<3, wp::float32> & adj_u_in,
    bool & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/smooth.py:3880
static void adj__solve_LD_sparse_diag_fn_0(
    wp::array_t<wp::int32> var_qLD_block_adr,
    wp::array_t<wp::float32> var_D_in,
    wp::array_t<wp::float32> var_x_in,
    wp::int32 var_worldid,
    wp::int32 var_dofid,
    wp::array_t<wp::float32> var_x_out,
    wp::array_t<wp::int32> & adj_qLD_block_adr,
    wp::array_t<wp::float32> & adj_D_in,
    wp::array_t<wp::float32> & adj_x_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_dofid,
    wp::array_t<wp::float32> & adj_x_out)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__site_local_to_global_084f92a4 {
    wp::array_t<wp::int32> site_bodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> site_pos;
    wp::array_t<wp::quat_t<wp::float32>> site_quat;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> site_xpos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> site_xmat_out;
};


template <bool wp_linear_contiguous>
static void _site_local_to_global_084f92a4_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__site_local_to_global_084f92a4 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_site_bodyid = _wp_args->site_bodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_site_pos = _wp_args->site_pos;
    wp::array_t<wp::quat_t<wp::float32>> var_site_quat = _wp_args->site_quat;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_site_xpos_out = _wp_args->site_xpos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_site_xmat_out = _wp_args->site_xmat_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::vec_t<3, wp::float32>* var_6;
    wp::vec_t<3, wp::float32> var_7;
    const wp::int32 var_8 = 2;
    wp::vec_t<3, wp::float32> var_9;
    wp::quat_t<wp::float32>* var_10;
    wp::quat_t<wp::float32> var_11;
    const wp::int32 var_12 = 2;
    wp::quat_t<wp::float32> var_13;
    wp::shape_t* var_14;
    const wp::int32 var_15 = 0;
    wp::int32 var_16;
    wp::shape_t var_17;
    wp::int32 var_18;
    wp::vec_t<3, wp::float32>* var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::shape_t* var_24;
    const wp::int32 var_25 = 0;
    wp::int32 var_26;
    wp::shape_t var_27;
    wp::int32 var_28;
    wp::quat_t<wp::float32>* var_29;
    wp::quat_t<wp::float32> var_30;
    const wp::int32 var_31 = 2;
    wp::quat_t<wp::float32> var_32;
    wp::mat_t<3, 3, wp::float32> var_33;
    //---------
    // forward
    // def _site_local_to_global(                                                             <L 217>
    // worldid, siteid = wp.tid()                                                             <L 229>
    builtin_tid2d(var_0, var_1);
    // bodyid = site_bodyid[siteid]                                                           <L 230>
    var_2 = wp::address(var_site_bodyid, var_1);
    var_5 = wp::load(var_2, var_site_bodyid, var_4);
    var_3 = wp::copy(var_5);
    // xpos = xpos_in[worldid, bodyid]                                                        <L 231>
    var_6 = wp::address(var_xpos_in, var_0, var_3);
    var_9 = wp::load(var_6, var_xpos_in, var_8);
    var_7 = wp::copy(var_9);
    // xquat = xquat_in[worldid, bodyid]                                                      <L 232>
    var_10 = wp::address(var_xquat_in, var_0, var_3);
    var_13 = wp::load(var_10, var_xquat_in, var_12);
    var_11 = wp::copy(var_13);
    // site_xpos_out[worldid, siteid] = xpos + math.rot_vec_quat(site_pos[worldid % site_pos.shape[0], siteid], xquat)       <L 233>
    var_14 = &(var_site_pos.shape);
    var_17 = wp::load(var_14);
    var_16 = wp::extract(var_17, var_15);
    var_18 = wp::mod(var_0, var_16);
    var_19 = wp::address(var_site_pos, var_18, var_1);
    var_22 = wp::load(var_19, var_site_pos, var_21);
    var_20 = rot_vec_quat_0(var_22, var_11);
    var_23 = wp::add(var_7, var_20);
    wp::array_store(var_site_xpos_out, var_0, var_1, var_23);
    // site_xmat_out[worldid, siteid] = math.quat_to_mat(math.mul_quat(xquat, site_quat[worldid % site_quat.shape[0], siteid]))       <L 234>
    var_24 = &(var_site_quat.shape);
    var_27 = wp::load(var_24);
    var_26 = wp::extract(var_27, var_25);
    var_28 = wp::mod(var_0, var_26);
    var_29 = wp::address(var_site_quat, var_28, var_1);
    var_32 = wp::load(var_29, var_site_quat, var_31);
    var_30 = mul_quat_0(var_11, var_32);
    var_33 = quat_to_mat_0(var_30);
    wp::array_store(var_site_xmat_out, var_0, var_1, var_33);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _site_local_to_global_084f92a4_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__site_local_to_global_084f92a4 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _site_local_to_global_084f92a4_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _site_local_to_global_084f92a4_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _site_local_to_global_084f92a4_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__site_local_to_global_084f92a4 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _site_local_to_global_084f92a4_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _site_local_to_global_084f92a4_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__site_local_to_global_084f92a4 *_wp_args)
{
    _site_local_to_global_084f92a4_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__subtree_com_world_0b05c172 {
    wp::int32 nbody;
    wp::array_t<wp::float32> body_mass;
    wp::array_t<wp::float32> body_subtreemass;
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_out;
};


template <bool wp_linear_contiguous>
static void _subtree_com_world_0b05c172_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__subtree_com_world_0b05c172 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nbody = _wp_args->nbody;
    wp::array_t<wp::float32> var_body_mass = _wp_args->body_mass;
    wp::array_t<wp::float32> var_body_subtreemass = _wp_args->body_subtreemass;
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_out = _wp_args->subtree_com_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::shape_t* var_1;
    const wp::int32 var_2 = 0;
    wp::int32 var_3;
    wp::shape_t var_4;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    wp::vec_t<3, wp::float32>* var_7;
    wp::shape_t* var_8;
    const wp::int32 var_9 = 0;
    wp::int32 var_10;
    wp::shape_t var_11;
    wp::int32 var_12;
    const wp::int32 var_13 = 0;
    wp::float32* var_14;
    wp::vec_t<3, wp::float32> var_15;
    const wp::int32 var_16 = 2;
    wp::vec_t<3, wp::float32> var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    bool var_22;
    wp::vec_t<3, wp::float32>* var_23;
    wp::float32* var_24;
    wp::vec_t<3, wp::float32> var_25;
    const wp::int32 var_26 = 2;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 2;
    wp::float32 var_29;
    wp::vec_t<3, wp::float32> var_30;
    wp::int32* var_31;
    wp::int32 var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    const wp::int32 var_35 = 0;
    wp::float32* var_36;
    wp::float32 var_37;
    const wp::int32 var_38 = 2;
    wp::float32 var_39;
    const wp::float32 var_40 = 1e-15;
    bool var_41;
    const wp::int32 var_42 = 0;
    wp::vec_t<3, wp::float32>* var_43;
    wp::vec_t<3, wp::float32> var_44;
    const wp::int32 var_45 = 2;
    wp::vec_t<3, wp::float32> var_46;
    wp::vec_t<3, wp::float32> var_47;
    wp::vec_t<3, wp::float32> var_48;
    const wp::int32 var_49 = 0;
    //---------
    // forward
    // def _subtree_com_world(                                                                <L 940>
    // worldid = wp.tid()                                                                     <L 952>
    var_0 = builtin_tid1d();
    // subtreemass_id = worldid % body_subtreemass.shape[0]                                   <L 953>
    var_1 = &(var_body_subtreemass.shape);
    var_4 = wp::load(var_1);
    var_3 = wp::extract(var_4, var_2);
    var_5 = wp::mod(var_0, var_3);
    // com = xipos_in[worldid, 0] * body_mass[worldid % body_mass.shape[0], 0]                <L 955>
    var_7 = wp::address(var_xipos_in, var_0, var_6);
    var_8 = &(var_body_mass.shape);
    var_11 = wp::load(var_8);
    var_10 = wp::extract(var_11, var_9);
    var_12 = wp::mod(var_0, var_10);
    var_14 = wp::address(var_body_mass, var_12, var_13);
    var_17 = wp::load(var_7, var_xipos_in, var_16);
    var_19 = wp::load(var_14, var_body_mass, var_18);
    var_15 = wp::mul(var_17, var_19);
    // rootid = int(1)                                                                        <L 956>
    var_21 = wp::int(var_20);
    // while rootid < nbody:                                                                  <L 957>
    start_while_0:;
    var_22 = (var_21 < var_nbody);
    if ((var_22) == false) goto end_while_0;
        // com += subtree_com_in[worldid, rootid] * body_subtreemass[subtreemass_id, rootid]       <L 958>
        var_23 = wp::address(var_subtree_com_in, var_0, var_21);
        var_24 = wp::address(var_body_subtreemass, var_5, var_21);
        var_27 = wp::load(var_23, var_subtree_com_in, var_26);
        var_29 = wp::load(var_24, var_body_subtreemass, var_28);
        var_25 = wp::mul(var_27, var_29);
        var_30 = wp::add(var_15, var_25);
        // rootid += body_subtreenum[rootid]                                                  <L 959>
        var_31 = wp::address(var_body_subtreenum, var_21);
        var_34 = wp::load(var_31, var_body_subtreenum, var_33);
        var_32 = wp::add(var_21, var_34);
        wp::assign(var_15, var_30);
        wp::assign(var_21, var_32);
    goto start_while_0;
    end_while_0:;
    // mass = body_subtreemass[subtreemass_id, 0]                                             <L 961>
    var_36 = wp::address(var_body_subtreemass, var_5, var_35);
    var_39 = wp::load(var_36, var_body_subtreemass, var_38);
    var_37 = wp::copy(var_39);
    // if mass < MJ_MINVAL:                                                                   <L 962>
    var_41 = (var_37 < var_40);
    if (var_41) {
        // com = xipos_in[worldid, 0]                                                         <L 963>
        var_43 = wp::address(var_xipos_in, var_0, var_42);
        var_46 = wp::load(var_43, var_xipos_in, var_45);
        var_44 = wp::copy(var_46);
    }
    else {
        // com /= mass                                                                        <L 965>
        var_47 = wp::div(var_15, var_37);
    }
    var_48 = wp::where(var_41, var_44, var_47);
    // subtree_com_out[worldid, 0] = com                                                      <L 966>
    wp::array_store(var_subtree_com_out, var_0, var_49, var_48);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _subtree_com_world_0b05c172_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__subtree_com_world_0b05c172 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _subtree_com_world_0b05c172_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _subtree_com_world_0b05c172_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _subtree_com_world_0b05c172_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__subtree_com_world_0b05c172 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _subtree_com_world_0b05c172_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _subtree_com_world_0b05c172_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__subtree_com_world_0b05c172 *_wp_args)
{
    _subtree_com_world_0b05c172_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__comvel_branch_0f933c58 {
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::int32> body_jntnum;
    wp::array_t<wp::int32> body_jntadr;
    wp::array_t<wp::int32> body_dofadr;
    wp::array_t<wp::int32> jnt_type;
    wp::array_t<wp::int32> body_branches;
    wp::array_t<wp::int32> body_branch_start;
    wp::array_t<wp::float32> qvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cvel_out;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_dot_out;
};


template <bool wp_linear_contiguous>
static void _comvel_branch_0f933c58_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__comvel_branch_0f933c58 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::int32> var_body_jntnum = _wp_args->body_jntnum;
    wp::array_t<wp::int32> var_body_jntadr = _wp_args->body_jntadr;
    wp::array_t<wp::int32> var_body_dofadr = _wp_args->body_dofadr;
    wp::array_t<wp::int32> var_jnt_type = _wp_args->jnt_type;
    wp::array_t<wp::int32> var_body_branches = _wp_args->body_branches;
    wp::array_t<wp::int32> var_body_branch_start = _wp_args->body_branch_start;
    wp::array_t<wp::float32> var_qvel_in = _wp_args->qvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_out = _wp_args->cvel_out;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_dot_out = _wp_args->cdof_dot_out;
    //---------
    // primal vars
    wp::int32 var_0;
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
    wp::array_t<wp::float32> var_12;
    wp::array_t<wp::vec_t<6, wp::float32>> var_13;
    wp::range_t var_14;
    wp::int32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::int32* var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::vec_t<6, wp::float32>* var_24;
    wp::vec_t<6, wp::float32> var_25;
    const wp::int32 var_26 = 2;
    wp::vec_t<6, wp::float32> var_27;
    wp::int32* var_28;
    wp::int32 var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::int32* var_32;
    wp::int32 var_33;
    const wp::int32 var_34 = 1;
    wp::int32 var_35;
    wp::int32* var_36;
    wp::int32 var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    const wp::int32 var_40 = 0;
    bool var_41;
    wp::int32 var_42;
    wp::range_t var_43;
    wp::int32 var_44;
    wp::int32* var_45;
    wp::int32 var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    const wp::int32 var_49 = 0;
    bool var_50;
    const wp::int32 var_51 = 0;
    wp::int32 var_52;
    wp::vec_t<6, wp::float32>* var_53;
    const wp::int32 var_54 = 0;
    wp::int32 var_55;
    wp::float32* var_56;
    wp::vec_t<6, wp::float32> var_57;
    const wp::int32 var_58 = 1;
    wp::vec_t<6, wp::float32> var_59;
    const wp::int32 var_60 = 1;
    wp::float32 var_61;
    wp::vec_t<6, wp::float32> var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::vec_t<6, wp::float32>* var_65;
    const wp::int32 var_66 = 1;
    wp::int32 var_67;
    wp::float32* var_68;
    wp::vec_t<6, wp::float32> var_69;
    const wp::int32 var_70 = 1;
    wp::vec_t<6, wp::float32> var_71;
    const wp::int32 var_72 = 1;
    wp::float32 var_73;
    wp::vec_t<6, wp::float32> var_74;
    const wp::int32 var_75 = 2;
    wp::int32 var_76;
    wp::vec_t<6, wp::float32>* var_77;
    const wp::int32 var_78 = 2;
    wp::int32 var_79;
    wp::float32* var_80;
    wp::vec_t<6, wp::float32> var_81;
    const wp::int32 var_82 = 1;
    wp::vec_t<6, wp::float32> var_83;
    const wp::int32 var_84 = 1;
    wp::float32 var_85;
    wp::vec_t<6, wp::float32> var_86;
    const wp::float32 var_87 = 0.0;
    const wp::float32 var_88 = 0.0;
    const wp::float32 var_89 = 0.0;
    const wp::float32 var_90 = 0.0;
    const wp::float32 var_91 = 0.0;
    const wp::float32 var_92 = 0.0;
    wp::vec_t<6, wp::float32> var_93;
    const wp::int32 var_94 = 0;
    wp::int32 var_95;
    const wp::float32 var_96 = 0.0;
    const wp::float32 var_97 = 0.0;
    const wp::float32 var_98 = 0.0;
    const wp::float32 var_99 = 0.0;
    const wp::float32 var_100 = 0.0;
    const wp::float32 var_101 = 0.0;
    wp::vec_t<6, wp::float32> var_102;
    const wp::int32 var_103 = 1;
    wp::int32 var_104;
    const wp::float32 var_105 = 0.0;
    const wp::float32 var_106 = 0.0;
    const wp::float32 var_107 = 0.0;
    const wp::float32 var_108 = 0.0;
    const wp::float32 var_109 = 0.0;
    const wp::float32 var_110 = 0.0;
    wp::vec_t<6, wp::float32> var_111;
    const wp::int32 var_112 = 2;
    wp::int32 var_113;
    const wp::int32 var_114 = 3;
    wp::int32 var_115;
    wp::vec_t<6, wp::float32>* var_116;
    wp::vec_t<6, wp::float32> var_117;
    const wp::int32 var_118 = 1;
    wp::vec_t<6, wp::float32> var_119;
    const wp::int32 var_120 = 3;
    wp::int32 var_121;
    const wp::int32 var_122 = 4;
    wp::int32 var_123;
    wp::vec_t<6, wp::float32>* var_124;
    wp::vec_t<6, wp::float32> var_125;
    const wp::int32 var_126 = 1;
    wp::vec_t<6, wp::float32> var_127;
    const wp::int32 var_128 = 4;
    wp::int32 var_129;
    const wp::int32 var_130 = 5;
    wp::int32 var_131;
    wp::vec_t<6, wp::float32>* var_132;
    wp::vec_t<6, wp::float32> var_133;
    const wp::int32 var_134 = 1;
    wp::vec_t<6, wp::float32> var_135;
    const wp::int32 var_136 = 5;
    wp::int32 var_137;
    const wp::int32 var_138 = 3;
    wp::int32 var_139;
    wp::vec_t<6, wp::float32>* var_140;
    const wp::int32 var_141 = 3;
    wp::int32 var_142;
    wp::float32* var_143;
    wp::vec_t<6, wp::float32> var_144;
    const wp::int32 var_145 = 1;
    wp::vec_t<6, wp::float32> var_146;
    const wp::int32 var_147 = 1;
    wp::float32 var_148;
    wp::vec_t<6, wp::float32> var_149;
    const wp::int32 var_150 = 4;
    wp::int32 var_151;
    wp::vec_t<6, wp::float32>* var_152;
    const wp::int32 var_153 = 4;
    wp::int32 var_154;
    wp::float32* var_155;
    wp::vec_t<6, wp::float32> var_156;
    const wp::int32 var_157 = 1;
    wp::vec_t<6, wp::float32> var_158;
    const wp::int32 var_159 = 1;
    wp::float32 var_160;
    wp::vec_t<6, wp::float32> var_161;
    const wp::int32 var_162 = 5;
    wp::int32 var_163;
    wp::vec_t<6, wp::float32>* var_164;
    const wp::int32 var_165 = 5;
    wp::int32 var_166;
    wp::float32* var_167;
    wp::vec_t<6, wp::float32> var_168;
    const wp::int32 var_169 = 1;
    wp::vec_t<6, wp::float32> var_170;
    const wp::int32 var_171 = 1;
    wp::float32 var_172;
    wp::vec_t<6, wp::float32> var_173;
    const wp::int32 var_174 = 6;
    wp::int32 var_175;
    const wp::int32 var_176 = 1;
    bool var_177;
    const wp::int32 var_178 = 0;
    wp::int32 var_179;
    wp::vec_t<6, wp::float32>* var_180;
    wp::vec_t<6, wp::float32> var_181;
    const wp::int32 var_182 = 1;
    wp::vec_t<6, wp::float32> var_183;
    const wp::int32 var_184 = 0;
    wp::int32 var_185;
    const wp::int32 var_186 = 1;
    wp::int32 var_187;
    wp::vec_t<6, wp::float32>* var_188;
    wp::vec_t<6, wp::float32> var_189;
    const wp::int32 var_190 = 1;
    wp::vec_t<6, wp::float32> var_191;
    const wp::int32 var_192 = 1;
    wp::int32 var_193;
    const wp::int32 var_194 = 2;
    wp::int32 var_195;
    wp::vec_t<6, wp::float32>* var_196;
    wp::vec_t<6, wp::float32> var_197;
    const wp::int32 var_198 = 1;
    wp::vec_t<6, wp::float32> var_199;
    const wp::int32 var_200 = 2;
    wp::int32 var_201;
    const wp::int32 var_202 = 0;
    wp::int32 var_203;
    wp::vec_t<6, wp::float32>* var_204;
    const wp::int32 var_205 = 0;
    wp::int32 var_206;
    wp::float32* var_207;
    wp::vec_t<6, wp::float32> var_208;
    const wp::int32 var_209 = 1;
    wp::vec_t<6, wp::float32> var_210;
    const wp::int32 var_211 = 1;
    wp::float32 var_212;
    wp::vec_t<6, wp::float32> var_213;
    const wp::int32 var_214 = 1;
    wp::int32 var_215;
    wp::vec_t<6, wp::float32>* var_216;
    const wp::int32 var_217 = 1;
    wp::int32 var_218;
    wp::float32* var_219;
    wp::vec_t<6, wp::float32> var_220;
    const wp::int32 var_221 = 1;
    wp::vec_t<6, wp::float32> var_222;
    const wp::int32 var_223 = 1;
    wp::float32 var_224;
    wp::vec_t<6, wp::float32> var_225;
    const wp::int32 var_226 = 2;
    wp::int32 var_227;
    wp::vec_t<6, wp::float32>* var_228;
    const wp::int32 var_229 = 2;
    wp::int32 var_230;
    wp::float32* var_231;
    wp::vec_t<6, wp::float32> var_232;
    const wp::int32 var_233 = 1;
    wp::vec_t<6, wp::float32> var_234;
    const wp::int32 var_235 = 1;
    wp::float32 var_236;
    wp::vec_t<6, wp::float32> var_237;
    const wp::int32 var_238 = 3;
    wp::int32 var_239;
    wp::vec_t<6, wp::float32>* var_240;
    wp::vec_t<6, wp::float32> var_241;
    const wp::int32 var_242 = 1;
    wp::vec_t<6, wp::float32> var_243;
    wp::vec_t<6, wp::float32>* var_244;
    wp::float32* var_245;
    wp::vec_t<6, wp::float32> var_246;
    const wp::int32 var_247 = 1;
    wp::vec_t<6, wp::float32> var_248;
    const wp::int32 var_249 = 1;
    wp::float32 var_250;
    wp::vec_t<6, wp::float32> var_251;
    const wp::int32 var_252 = 1;
    wp::int32 var_253;
    wp::vec_t<6, wp::float32> var_254;
    wp::int32 var_255;
    wp::vec_t<6, wp::float32> var_256;
    wp::int32 var_257;
    //---------
    // forward
    // def _comvel_branch(                                                                    <L 3049>
    // worldid, branchid = wp.tid()                                                           <L 3065>
    builtin_tid2d(var_0, var_1);
    // start = body_branch_start[branchid]                                                    <L 3067>
    var_2 = wp::address(var_body_branch_start, var_1);
    var_5 = wp::load(var_2, var_body_branch_start, var_4);
    var_3 = wp::copy(var_5);
    // end = body_branch_start[branchid + 1]                                                  <L 3068>
    var_7 = wp::add(var_1, var_6);
    var_8 = wp::address(var_body_branch_start, var_7);
    var_11 = wp::load(var_8, var_body_branch_start, var_10);
    var_9 = wp::copy(var_11);
    // qvel = qvel_in[worldid]                                                                <L 3070>
    var_12 = wp::view(var_qvel_in, var_0);
    // cdof = cdof_in[worldid]                                                                <L 3071>
    var_13 = wp::view(var_cdof_in, var_0);
    // for i in range(start, end):                                                            <L 3073>
    var_14 = wp::range(var_3, var_9);
    start_for_0:;
        if (iter_cmp(var_14) == 0) goto end_for_0;
        var_15 = wp::iter_next(var_14);
        // bodyid = body_branches[i]                                                          <L 3074>
        var_16 = wp::address(var_body_branches, var_15);
        var_19 = wp::load(var_16, var_body_branches, var_18);
        var_17 = wp::copy(var_19);
        // pid = body_parentid[bodyid]                                                        <L 3075>
        var_20 = wp::address(var_body_parentid, var_17);
        var_23 = wp::load(var_20, var_body_parentid, var_22);
        var_21 = wp::copy(var_23);
        // cvel = cvel_out[worldid, pid]                                                      <L 3076>
        var_24 = wp::address(var_cvel_out, var_0, var_21);
        var_27 = wp::load(var_24, var_cvel_out, var_26);
        var_25 = wp::copy(var_27);
        // dofid = body_dofadr[bodyid]                                                        <L 3077>
        var_28 = wp::address(var_body_dofadr, var_17);
        var_31 = wp::load(var_28, var_body_dofadr, var_30);
        var_29 = wp::copy(var_31);
        // jntid = body_jntadr[bodyid]                                                        <L 3078>
        var_32 = wp::address(var_body_jntadr, var_17);
        var_35 = wp::load(var_32, var_body_jntadr, var_34);
        var_33 = wp::copy(var_35);
        // jntnum = body_jntnum[bodyid]                                                       <L 3079>
        var_36 = wp::address(var_body_jntnum, var_17);
        var_39 = wp::load(var_36, var_body_jntnum, var_38);
        var_37 = wp::copy(var_39);
        // if jntnum == 0:                                                                    <L 3081>
        var_41 = (var_37 == var_40);
        if (var_41) {
            // cvel_out[worldid, bodyid] = cvel                                               <L 3082>
            wp::array_store(var_cvel_out, var_0, var_17, var_25);
            // continue                                                                       <L 3083>
            goto start_for_0;
        }
        // for j in range(jntid, jntid + jntnum):                                             <L 3085>
        var_42 = wp::add(var_33, var_37);
        var_43 = wp::range(var_33, var_42);
        start_for_2:;
            if (iter_cmp(var_43) == 0) goto end_for_2;
            var_44 = wp::iter_next(var_43);
            // jnttype = jnt_type[j]                                                          <L 3086>
            var_45 = wp::address(var_jnt_type, var_44);
            var_48 = wp::load(var_45, var_jnt_type, var_47);
            var_46 = wp::copy(var_48);
            // if jnttype == JointType.FREE:                                                  <L 3088>
            var_50 = (var_46 == var_49);
            if (var_50) {
                // cvel += cdof[dofid + 0] * qvel[dofid + 0]                                  <L 3089>
                var_52 = wp::add(var_29, var_51);
                var_53 = wp::address(var_13, var_52);
                var_55 = wp::add(var_29, var_54);
                var_56 = wp::address(var_12, var_55);
                var_59 = wp::load(var_53, var_13, var_58);
                var_61 = wp::load(var_56, var_12, var_60);
                var_57 = wp::mul(var_59, var_61);
                var_62 = wp::add(var_25, var_57);
                // cvel += cdof[dofid + 1] * qvel[dofid + 1]                                  <L 3090>
                var_64 = wp::add(var_29, var_63);
                var_65 = wp::address(var_13, var_64);
                var_67 = wp::add(var_29, var_66);
                var_68 = wp::address(var_12, var_67);
                var_71 = wp::load(var_65, var_13, var_70);
                var_73 = wp::load(var_68, var_12, var_72);
                var_69 = wp::mul(var_71, var_73);
                var_74 = wp::add(var_62, var_69);
                // cvel += cdof[dofid + 2] * qvel[dofid + 2]                                  <L 3091>
                var_76 = wp::add(var_29, var_75);
                var_77 = wp::address(var_13, var_76);
                var_79 = wp::add(var_29, var_78);
                var_80 = wp::address(var_12, var_79);
                var_83 = wp::load(var_77, var_13, var_82);
                var_85 = wp::load(var_80, var_12, var_84);
                var_81 = wp::mul(var_83, var_85);
                var_86 = wp::add(var_74, var_81);
                // cdof_dot_out[worldid, dofid + 0] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)       <L 3093>
                var_93 = wp::vec_t<6, wp::float32>({var_87, var_88, var_89, var_90, var_91, var_92});
                var_95 = wp::add(var_29, var_94);
                wp::array_store(var_cdof_dot_out, var_0, var_95, var_93);
                // cdof_dot_out[worldid, dofid + 1] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)       <L 3094>
                var_102 = wp::vec_t<6, wp::float32>({var_96, var_97, var_98, var_99, var_100, var_101});
                var_104 = wp::add(var_29, var_103);
                wp::array_store(var_cdof_dot_out, var_0, var_104, var_102);
                // cdof_dot_out[worldid, dofid + 2] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)       <L 3095>
                var_111 = wp::vec_t<6, wp::float32>({var_105, var_106, var_107, var_108, var_109, var_110});
                var_113 = wp::add(var_29, var_112);
                wp::array_store(var_cdof_dot_out, var_0, var_113, var_111);
                // cdof_dot_out[worldid, dofid + 3] = math.motion_cross(cvel, cdof[dofid + 3])       <L 3096>
                var_115 = wp::add(var_29, var_114);
                var_116 = wp::address(var_13, var_115);
                var_119 = wp::load(var_116, var_13, var_118);
                var_117 = motion_cross_0(var_86, var_119);
                var_121 = wp::add(var_29, var_120);
                wp::array_store(var_cdof_dot_out, var_0, var_121, var_117);
                // cdof_dot_out[worldid, dofid + 4] = math.motion_cross(cvel, cdof[dofid + 4])       <L 3097>
                var_123 = wp::add(var_29, var_122);
                var_124 = wp::address(var_13, var_123);
                var_127 = wp::load(var_124, var_13, var_126);
                var_125 = motion_cross_0(var_86, var_127);
                var_129 = wp::add(var_29, var_128);
                wp::array_store(var_cdof_dot_out, var_0, var_129, var_125);
                // cdof_dot_out[worldid, dofid + 5] = math.motion_cross(cvel, cdof[dofid + 5])       <L 3098>
                var_131 = wp::add(var_29, var_130);
                var_132 = wp::address(var_13, var_131);
                var_135 = wp::load(var_132, var_13, var_134);
                var_133 = motion_cross_0(var_86, var_135);
                var_137 = wp::add(var_29, var_136);
                wp::array_store(var_cdof_dot_out, var_0, var_137, var_133);
                // cvel += cdof[dofid + 3] * qvel[dofid + 3]                                  <L 3100>
                var_139 = wp::add(var_29, var_138);
                var_140 = wp::address(var_13, var_139);
                var_142 = wp::add(var_29, var_141);
                var_143 = wp::address(var_12, var_142);
                var_146 = wp::load(var_140, var_13, var_145);
                var_148 = wp::load(var_143, var_12, var_147);
                var_144 = wp::mul(var_146, var_148);
                var_149 = wp::add(var_86, var_144);
                // cvel += cdof[dofid + 4] * qvel[dofid + 4]                                  <L 3101>
                var_151 = wp::add(var_29, var_150);
                var_152 = wp::address(var_13, var_151);
                var_154 = wp::add(var_29, var_153);
                var_155 = wp::address(var_12, var_154);
                var_158 = wp::load(var_152, var_13, var_157);
                var_160 = wp::load(var_155, var_12, var_159);
                var_156 = wp::mul(var_158, var_160);
                var_161 = wp::add(var_149, var_156);
                // cvel += cdof[dofid + 5] * qvel[dofid + 5]                                  <L 3102>
                var_163 = wp::add(var_29, var_162);
                var_164 = wp::address(var_13, var_163);
                var_166 = wp::add(var_29, var_165);
                var_167 = wp::address(var_12, var_166);
                var_170 = wp::load(var_164, var_13, var_169);
                var_172 = wp::load(var_167, var_12, var_171);
                var_168 = wp::mul(var_170, var_172);
                var_173 = wp::add(var_161, var_168);
                // dofid += 6                                                                 <L 3104>
                var_175 = wp::add(var_29, var_174);
            }
            else {
                // elif jnttype == JointType.BALL:                                            <L 3105>
                var_177 = (var_46 == var_176);
                if (var_177) {
                    // cdof_dot_out[worldid, dofid + 0] = math.motion_cross(cvel, cdof[dofid + 0])       <L 3106>
                    var_179 = wp::add(var_29, var_178);
                    var_180 = wp::address(var_13, var_179);
                    var_183 = wp::load(var_180, var_13, var_182);
                    var_181 = motion_cross_0(var_25, var_183);
                    var_185 = wp::add(var_29, var_184);
                    wp::array_store(var_cdof_dot_out, var_0, var_185, var_181);
                    // cdof_dot_out[worldid, dofid + 1] = math.motion_cross(cvel, cdof[dofid + 1])       <L 3107>
                    var_187 = wp::add(var_29, var_186);
                    var_188 = wp::address(var_13, var_187);
                    var_191 = wp::load(var_188, var_13, var_190);
                    var_189 = motion_cross_0(var_25, var_191);
                    var_193 = wp::add(var_29, var_192);
                    wp::array_store(var_cdof_dot_out, var_0, var_193, var_189);
                    // cdof_dot_out[worldid, dofid + 2] = math.motion_cross(cvel, cdof[dofid + 2])       <L 3108>
                    var_195 = wp::add(var_29, var_194);
                    var_196 = wp::address(var_13, var_195);
                    var_199 = wp::load(var_196, var_13, var_198);
                    var_197 = motion_cross_0(var_25, var_199);
                    var_201 = wp::add(var_29, var_200);
                    wp::array_store(var_cdof_dot_out, var_0, var_201, var_197);
                    // cvel += cdof[dofid + 0] * qvel[dofid + 0]                              <L 3110>
                    var_203 = wp::add(var_29, var_202);
                    var_204 = wp::address(var_13, var_203);
                    var_206 = wp::add(var_29, var_205);
                    var_207 = wp::address(var_12, var_206);
                    var_210 = wp::load(var_204, var_13, var_209);
                    var_212 = wp::load(var_207, var_12, var_211);
                    var_208 = wp::mul(var_210, var_212);
                    var_213 = wp::add(var_25, var_208);
                    // cvel += cdof[dofid + 1] * qvel[dofid + 1]                              <L 3111>
                    var_215 = wp::add(var_29, var_214);
                    var_216 = wp::address(var_13, var_215);
                    var_218 = wp::add(var_29, var_217);
                    var_219 = wp::address(var_12, var_218);
                    var_222 = wp::load(var_216, var_13, var_221);
                    var_224 = wp::load(var_219, var_12, var_223);
                    var_220 = wp::mul(var_222, var_224);
                    var_225 = wp::add(var_213, var_220);
                    // cvel += cdof[dofid + 2] * qvel[dofid + 2]                              <L 3112>
                    var_227 = wp::add(var_29, var_226);
                    var_228 = wp::address(var_13, var_227);
                    var_230 = wp::add(var_29, var_229);
                    var_231 = wp::address(var_12, var_230);
                    var_234 = wp::load(var_228, var_13, var_233);
                    var_236 = wp::load(var_231, var_12, var_235);
                    var_232 = wp::mul(var_234, var_236);
                    var_237 = wp::add(var_225, var_232);
                    // dofid += 3                                                             <L 3114>
                    var_239 = wp::add(var_29, var_238);
                }
                else {
                    // cdof_dot_out[worldid, dofid] = math.motion_cross(cvel, cdof[dofid])       <L 3116>
                    var_240 = wp::address(var_13, var_29);
                    var_243 = wp::load(var_240, var_13, var_242);
                    var_241 = motion_cross_0(var_25, var_243);
                    wp::array_store(var_cdof_dot_out, var_0, var_29, var_241);
                    // cvel += cdof[dofid] * qvel[dofid]                                      <L 3117>
                    var_244 = wp::address(var_13, var_29);
                    var_245 = wp::address(var_12, var_29);
                    var_248 = wp::load(var_244, var_13, var_247);
                    var_250 = wp::load(var_245, var_12, var_249);
                    var_246 = wp::mul(var_248, var_250);
                    var_251 = wp::add(var_25, var_246);
                    // dofid += 1                                                             <L 3119>
                    var_253 = wp::add(var_29, var_252);
                }
                var_254 = wp::where(var_177, var_237, var_251);
                var_255 = wp::where(var_177, var_239, var_253);
            }
            var_256 = wp::where(var_50, var_173, var_254);
            var_257 = wp::where(var_50, var_175, var_255);
            wp::assign(var_25, var_256);
            wp::assign(var_29, var_257);
            goto start_for_2;
        end_for_2:;
        // cvel_out[worldid, bodyid] = cvel                                                   <L 3121>
        wp::array_store(var_cvel_out, var_0, var_17, var_25);
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _comvel_branch_0f933c58_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__comvel_branch_0f933c58 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _comvel_branch_0f933c58_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _comvel_branch_0f933c58_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _comvel_branch_0f933c58_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__comvel_branch_0f933c58 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _comvel_branch_0f933c58_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _comvel_branch_0f933c58_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__comvel_branch_0f933c58 *_wp_args)
{
    _comvel_branch_0f933c58_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__M_12673900 {
    wp::array_t<wp::int32> jnt_actuatorid;
    wp::array_t<wp::int32> dof_bodyid;
    wp::array_t<wp::int32> dof_jntid;
    wp::array_t<wp::int32> dof_parentid;
    wp::array_t<wp::float32> dof_armature;
    wp::array_t<wp::int32> actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> actuator_trnid;
    wp::array_t<wp::float32> actuator_armature;
    wp::array_t<wp::vec_t<6, wp::float32>> actuator_gear;
    wp::array_t<wp::int32> M_rownnz;
    wp::array_t<wp::int32> M_rowadr;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<10, wp::float32>> crb_in;
    wp::array_t<wp::float32> M_out;
};


template <bool wp_linear_contiguous>
static void _M_12673900_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__M_12673900 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_jnt_actuatorid = _wp_args->jnt_actuatorid;
    wp::array_t<wp::int32> var_dof_bodyid = _wp_args->dof_bodyid;
    wp::array_t<wp::int32> var_dof_jntid = _wp_args->dof_jntid;
    wp::array_t<wp::int32> var_dof_parentid = _wp_args->dof_parentid;
    wp::array_t<wp::float32> var_dof_armature = _wp_args->dof_armature;
    wp::array_t<wp::int32> var_actuator_trntype = _wp_args->actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid = _wp_args->actuator_trnid;
    wp::array_t<wp::float32> var_actuator_armature = _wp_args->actuator_armature;
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear = _wp_args->actuator_gear;
    wp::array_t<wp::int32> var_M_rownnz = _wp_args->M_rownnz;
    wp::array_t<wp::int32> var_M_rowadr = _wp_args->M_rowadr;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<10, wp::float32>> var_crb_in = _wp_args->crb_in;
    wp::array_t<wp::float32> var_M_out = _wp_args->M_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::vec_t<6, wp::float32>* var_16;
    wp::vec_t<6, wp::float32> var_17;
    const wp::int32 var_18 = 2;
    wp::vec_t<6, wp::float32> var_19;
    wp::vec_t<10, wp::float32>* var_20;
    wp::vec_t<6, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::vec_t<10, wp::float32> var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    wp::int32* var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 1;
    wp::int32 var_32;
    bool var_33;
    const wp::int32 var_34 = 0;
    bool var_35;
    bool var_36;
    wp::vec_t<6, wp::float32>* var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 2;
    wp::vec_t<6, wp::float32> var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    wp::int32* var_43;
    wp::int32 var_44;
    const wp::int32 var_45 = 1;
    wp::int32 var_46;
    //---------
    // forward
    // def _M(                                                                                <L 1286>
    // worldid, dofid = wp.tid()                                                              <L 1305>
    builtin_tid2d(var_0, var_1);
    // bodyid = dof_bodyid[dofid]                                                             <L 1306>
    var_2 = wp::address(var_dof_bodyid, var_1);
    var_5 = wp::load(var_2, var_dof_bodyid, var_4);
    var_3 = wp::copy(var_5);
    // rowadr = M_rowadr[dofid]                                                               <L 1307>
    var_6 = wp::address(var_M_rowadr, var_1);
    var_9 = wp::load(var_6, var_M_rowadr, var_8);
    var_7 = wp::copy(var_9);
    // madr_ij = rowadr + M_rownnz[dofid] - 1                                                 <L 1308>
    var_10 = wp::address(var_M_rownnz, var_1);
    var_13 = wp::load(var_10, var_M_rownnz, var_12);
    var_11 = wp::add(var_7, var_13);
    var_15 = wp::sub(var_11, var_14);
    // cdof = cdof_in[worldid, dofid]                                                         <L 1311>
    var_16 = wp::address(var_cdof_in, var_0, var_1);
    var_19 = wp::load(var_16, var_cdof_in, var_18);
    var_17 = wp::copy(var_19);
    // buf = math.inert_vec(crb_in[worldid, bodyid], cdof)                                    <L 1312>
    var_20 = wp::address(var_crb_in, var_0, var_3);
    var_23 = wp::load(var_20, var_crb_in, var_22);
    var_21 = inert_vec_0(var_23, var_17);
    // M_out[worldid, madr_ij] = util_misc.dof_armature_total(                                <L 1315>
    // jnt_actuatorid, dof_jntid, dof_armature, actuator_trntype, actuator_trnid, actuator_armature, actuator_gear, worldid, dofid       <L 1316>
    var_24 = dof_armature_total_0(var_jnt_actuatorid, var_dof_jntid, var_dof_armature, var_actuator_trntype, var_actuator_trnid, var_actuator_armature, var_actuator_gear, var_0, var_1);
    // ) + wp.dot(cdof, buf)                                                                  <L 1317>
    var_25 = wp::dot(var_17, var_21);
    var_26 = wp::add(var_24, var_25);
    // M_out[worldid, madr_ij] = util_misc.dof_armature_total(                                <L 1315>
    wp::array_store(var_M_out, var_0, var_15, var_26);
    // madr_ij -= 1                                                                           <L 1321>
    var_28 = wp::sub(var_15, var_27);
    // dofid = dof_parentid[dofid]                                                            <L 1322>
    var_29 = wp::address(var_dof_parentid, var_1);
    var_32 = wp::load(var_29, var_dof_parentid, var_31);
    var_30 = wp::copy(var_32);
    // while dofid >= 0 and madr_ij >= rowadr:                                                <L 1323>
    start_while_0:;
    var_35 = (var_30 >= var_34);
    var_33 = var_35;
    if (var_33) {
        var_36 = (var_28 >= var_7);
        var_33 = var_33 && var_36;
    }
    if ((var_33) == false) goto end_while_0;
        // M_out[worldid, madr_ij] = wp.dot(cdof_in[worldid, dofid], buf)                     <L 1324>
        var_37 = wp::address(var_cdof_in, var_0, var_30);
        var_40 = wp::load(var_37, var_cdof_in, var_39);
        var_38 = wp::dot(var_40, var_21);
        wp::array_store(var_M_out, var_0, var_28, var_38);
        // madr_ij -= 1                                                                       <L 1325>
        var_42 = wp::sub(var_28, var_41);
        // dofid = dof_parentid[dofid]                                                        <L 1326>
        var_43 = wp::address(var_dof_parentid, var_30);
        var_46 = wp::load(var_43, var_dof_parentid, var_45);
        var_44 = wp::copy(var_46);
        wp::assign(var_30, var_44);
        wp::assign(var_28, var_42);
    goto start_while_0;
    end_while_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _M_12673900_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__M_12673900 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _M_12673900_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _M_12673900_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _M_12673900_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__M_12673900 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _M_12673900_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _M_12673900_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__M_12673900 *_wp_args)
{
    _M_12673900_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cfrc_world_1444b4ff {
    wp::int32 nbody;
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_int_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_int_out;
};


template <bool wp_linear_contiguous>
static void _cfrc_world_1444b4ff_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__cfrc_world_1444b4ff *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nbody = _wp_args->nbody;
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_int_in = _wp_args->cfrc_int_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_int_out = _wp_args->cfrc_int_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<6, wp::float32> var_1;
    const wp::int32 var_2 = 1;
    wp::int32 var_3;
    bool var_4;
    wp::vec_t<6, wp::float32>* var_5;
    wp::vec_t<6, wp::float32> var_6;
    const wp::int32 var_7 = 2;
    wp::vec_t<6, wp::float32> var_8;
    wp::int32* var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    const wp::int32 var_13 = 0;
    //---------
    // forward
    // def _cfrc_world(                                                                       <L 1802>
    // worldid = wp.tid()                                                                     <L 1811>
    var_0 = builtin_tid1d();
    // frc = wp.spatial_vector()                                                              <L 1812>
    var_1 = wp::vec_t<6, wp::float32>();
    // rootid = int(1)                                                                        <L 1813>
    var_3 = wp::int(var_2);
    // while rootid < nbody:                                                                  <L 1814>
    start_while_0:;
    var_4 = (var_3 < var_nbody);
    if ((var_4) == false) goto end_while_0;
        // frc += cfrc_int_in[worldid, rootid]                                                <L 1815>
        var_5 = wp::address(var_cfrc_int_in, var_0, var_3);
        var_8 = wp::load(var_5, var_cfrc_int_in, var_7);
        var_6 = wp::add(var_1, var_8);
        // rootid += body_subtreenum[rootid]                                                  <L 1816>
        var_9 = wp::address(var_body_subtreenum, var_3);
        var_12 = wp::load(var_9, var_body_subtreenum, var_11);
        var_10 = wp::add(var_3, var_12);
        wp::assign(var_1, var_6);
        wp::assign(var_3, var_10);
    goto start_while_0;
    end_while_0:;
    // cfrc_int_out[worldid, 0] = frc                                                         <L 1817>
    wp::array_store(var_cfrc_int_out, var_0, var_13, var_1);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cfrc_world_1444b4ff_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__cfrc_world_1444b4ff *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cfrc_world_1444b4ff_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cfrc_world_1444b4ff_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cfrc_world_1444b4ff_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__cfrc_world_1444b4ff *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cfrc_world_1444b4ff_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cfrc_world_1444b4ff_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__cfrc_world_1444b4ff *_wp_args)
{
    _cfrc_world_1444b4ff_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__comvel_root_15820f35 {
    wp::array_t<wp::vec_t<6, wp::float32>> cvel_out;
};


template <bool wp_linear_contiguous>
static void _comvel_root_15820f35_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__comvel_root_15820f35 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_out = _wp_args->cvel_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::float32 var_2 = 0.0;
    const wp::int32 var_3 = 0;
    wp::vec_t<6, wp::float32>* var_4;
    //---------
    // forward
    // def _comvel_root(cvel_out: wp.array2d[wp.spatial_vector]):                             <L 3043>
    // worldid, elementid = wp.tid()                                                          <L 3044>
    builtin_tid2d(var_0, var_1);
    // cvel_out[worldid, 0][elementid] = 0.0                                                  <L 3045>
    var_4 = &(wp::index(var_cvel_out, var_0, var_3));
    wp::store(&(wp::index(var_cvel_out, var_0, var_3).component_ref(var_1)), var_2);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _comvel_root_15820f35_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__comvel_root_15820f35 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _comvel_root_15820f35_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _comvel_root_15820f35_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _comvel_root_15820f35_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__comvel_root_15820f35 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _comvel_root_15820f35_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _comvel_root_15820f35_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__comvel_root_15820f35 *_wp_args)
{
    _comvel_root_15820f35_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__light_local_to_global_1966b84b {
    wp::array_t<wp::int32> light_mode;
    wp::array_t<wp::int32> light_bodyid;
    wp::array_t<wp::int32> light_targetbodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> light_pos;
    wp::array_t<wp::vec_t<3, wp::float32>> light_dir;
    wp::array_t<wp::vec_t<3, wp::float32>> light_poscom0;
    wp::array_t<wp::vec_t<3, wp::float32>> light_pos0;
    wp::array_t<wp::vec_t<3, wp::float32>> light_dir0;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> light_xpos_out;
    wp::array_t<wp::vec_t<3, wp::float32>> light_xdir_out;
};


template <bool wp_linear_contiguous>
static void _light_local_to_global_1966b84b_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__light_local_to_global_1966b84b *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_light_mode = _wp_args->light_mode;
    wp::array_t<wp::int32> var_light_bodyid = _wp_args->light_bodyid;
    wp::array_t<wp::int32> var_light_targetbodyid = _wp_args->light_targetbodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_pos = _wp_args->light_pos;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_dir = _wp_args->light_dir;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_poscom0 = _wp_args->light_poscom0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_pos0 = _wp_args->light_pos0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_dir0 = _wp_args->light_dir0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_xpos_out = _wp_args->light_xpos_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_light_xdir_out = _wp_args->light_xdir_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 0;
    wp::int32 var_4;
    wp::shape_t var_5;
    wp::int32 var_6;
    wp::shape_t* var_7;
    const wp::int32 var_8 = 0;
    wp::int32 var_9;
    wp::shape_t var_10;
    wp::int32 var_11;
    bool var_12;
    wp::int32* var_13;
    const wp::int32 var_14 = 3;
    bool var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    wp::int32* var_18;
    const wp::int32 var_19 = 4;
    bool var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    bool var_23;
    wp::int32* var_24;
    const wp::int32 var_25 = 0;
    bool var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    bool var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::vec_t<3, wp::float32>* var_34;
    wp::vec_t<3, wp::float32> var_35;
    const wp::int32 var_36 = 2;
    wp::vec_t<3, wp::float32> var_37;
    wp::quat_t<wp::float32>* var_38;
    wp::quat_t<wp::float32> var_39;
    const wp::int32 var_40 = 2;
    wp::quat_t<wp::float32> var_41;
    wp::vec_t<3, wp::float32>* var_42;
    wp::vec_t<3, wp::float32> var_43;
    const wp::int32 var_44 = 2;
    wp::vec_t<3, wp::float32> var_45;
    wp::vec_t<3, wp::float32> var_46;
    wp::vec_t<3, wp::float32>* var_47;
    wp::vec_t<3, wp::float32> var_48;
    const wp::int32 var_49 = 2;
    wp::vec_t<3, wp::float32> var_50;
    wp::int32* var_51;
    const wp::int32 var_52 = 1;
    bool var_53;
    const wp::int32 var_54 = 1;
    wp::int32 var_55;
    wp::shape_t* var_56;
    const wp::int32 var_57 = 0;
    wp::int32 var_58;
    wp::shape_t var_59;
    wp::int32 var_60;
    wp::vec_t<3, wp::float32>* var_61;
    wp::vec_t<3, wp::float32> var_62;
    const wp::int32 var_63 = 2;
    wp::vec_t<3, wp::float32> var_64;
    wp::int32* var_65;
    const wp::int32 var_66 = 1;
    wp::int32 var_67;
    wp::vec_t<3, wp::float32>* var_68;
    wp::vec_t<3, wp::float32> var_69;
    const wp::int32 var_70 = 2;
    wp::vec_t<3, wp::float32> var_71;
    wp::shape_t* var_72;
    const wp::int32 var_73 = 0;
    wp::int32 var_74;
    wp::shape_t var_75;
    wp::int32 var_76;
    wp::vec_t<3, wp::float32>* var_77;
    wp::vec_t<3, wp::float32> var_78;
    const wp::int32 var_79 = 2;
    wp::vec_t<3, wp::float32> var_80;
    wp::int32* var_81;
    const wp::int32 var_82 = 2;
    bool var_83;
    const wp::int32 var_84 = 1;
    wp::int32 var_85;
    wp::shape_t* var_86;
    const wp::int32 var_87 = 0;
    wp::int32 var_88;
    wp::shape_t var_89;
    wp::int32 var_90;
    wp::vec_t<3, wp::float32>* var_91;
    wp::vec_t<3, wp::float32> var_92;
    const wp::int32 var_93 = 2;
    wp::vec_t<3, wp::float32> var_94;
    wp::int32* var_95;
    const wp::int32 var_96 = 1;
    wp::int32 var_97;
    wp::vec_t<3, wp::float32>* var_98;
    wp::shape_t* var_99;
    const wp::int32 var_100 = 0;
    wp::int32 var_101;
    wp::shape_t var_102;
    wp::int32 var_103;
    wp::vec_t<3, wp::float32>* var_104;
    wp::vec_t<3, wp::float32> var_105;
    const wp::int32 var_106 = 2;
    wp::vec_t<3, wp::float32> var_107;
    const wp::int32 var_108 = 2;
    wp::vec_t<3, wp::float32> var_109;
    bool var_110;
    wp::int32* var_111;
    const wp::int32 var_112 = 3;
    bool var_113;
    const wp::int32 var_114 = 1;
    wp::int32 var_115;
    wp::int32* var_116;
    const wp::int32 var_117 = 4;
    bool var_118;
    const wp::int32 var_119 = 1;
    wp::int32 var_120;
    wp::int32* var_121;
    wp::int32 var_122;
    const wp::int32 var_123 = 1;
    wp::int32 var_124;
    wp::vec_t<3, wp::float32>* var_125;
    wp::vec_t<3, wp::float32> var_126;
    const wp::int32 var_127 = 2;
    wp::vec_t<3, wp::float32> var_128;
    wp::quat_t<wp::float32>* var_129;
    wp::quat_t<wp::float32> var_130;
    const wp::int32 var_131 = 2;
    wp::quat_t<wp::float32> var_132;
    wp::vec_t<3, wp::float32>* var_133;
    wp::vec_t<3, wp::float32> var_134;
    const wp::int32 var_135 = 2;
    wp::vec_t<3, wp::float32> var_136;
    wp::vec_t<3, wp::float32> var_137;
    wp::int32* var_138;
    const wp::int32 var_139 = 1;
    wp::int32 var_140;
    wp::vec_t<3, wp::float32>* var_141;
    wp::vec_t<3, wp::float32> var_142;
    const wp::int32 var_143 = 2;
    wp::vec_t<3, wp::float32> var_144;
    wp::int32* var_145;
    const wp::int32 var_146 = 4;
    bool var_147;
    const wp::int32 var_148 = 1;
    wp::int32 var_149;
    wp::int32* var_150;
    const wp::int32 var_151 = 1;
    wp::int32 var_152;
    wp::vec_t<3, wp::float32>* var_153;
    wp::vec_t<3, wp::float32> var_154;
    const wp::int32 var_155 = 2;
    wp::vec_t<3, wp::float32> var_156;
    wp::vec_t<3, wp::float32> var_157;
    wp::vec_t<3, wp::float32>* var_158;
    wp::vec_t<3, wp::float32> var_159;
    const wp::int32 var_160 = 2;
    wp::vec_t<3, wp::float32> var_161;
    wp::int32* var_162;
    wp::int32 var_163;
    const wp::int32 var_164 = 1;
    wp::int32 var_165;
    wp::vec_t<3, wp::float32>* var_166;
    wp::vec_t<3, wp::float32> var_167;
    const wp::int32 var_168 = 2;
    wp::vec_t<3, wp::float32> var_169;
    wp::quat_t<wp::float32>* var_170;
    wp::quat_t<wp::float32> var_171;
    const wp::int32 var_172 = 2;
    wp::quat_t<wp::float32> var_173;
    wp::vec_t<3, wp::float32>* var_174;
    wp::vec_t<3, wp::float32> var_175;
    const wp::int32 var_176 = 2;
    wp::vec_t<3, wp::float32> var_177;
    wp::vec_t<3, wp::float32> var_178;
    wp::vec_t<3, wp::float32>* var_179;
    wp::vec_t<3, wp::float32> var_180;
    const wp::int32 var_181 = 2;
    wp::vec_t<3, wp::float32> var_182;
    wp::int32 var_183;
    wp::vec_t<3, wp::float32> var_184;
    wp::quat_t<wp::float32> var_185;
    wp::int32 var_186;
    wp::vec_t<3, wp::float32> var_187;
    wp::quat_t<wp::float32> var_188;
    wp::vec_t<3, wp::float32>* var_189;
    wp::vec_t<3, wp::float32> var_190;
    const wp::int32 var_191 = 2;
    wp::vec_t<3, wp::float32> var_192;
    //---------
    // forward
    // def _light_local_to_global(                                                            <L 1164>
    // worldid, lightid = wp.tid()                                                            <L 1182>
    builtin_tid2d(var_0, var_1);
    // light_pos_id = worldid % light_pos.shape[0]                                            <L 1183>
    var_2 = &(var_light_pos.shape);
    var_5 = wp::load(var_2);
    var_4 = wp::extract(var_5, var_3);
    var_6 = wp::mod(var_0, var_4);
    // light_dir_id = worldid % light_dir.shape[0]                                            <L 1184>
    var_7 = &(var_light_dir.shape);
    var_10 = wp::load(var_7);
    var_9 = wp::extract(var_10, var_8);
    var_11 = wp::mod(var_0, var_9);
    // is_target_light = (light_mode[lightid] == CamLightType.TARGETBODY) or (light_mode[lightid] == CamLightType.TARGETBODYCOM)       <L 1185>
    var_13 = wp::address(var_light_mode, var_1);
    var_17 = wp::load(var_13, var_light_mode, var_16);
    var_15 = (var_17 == var_14);
    var_12 = var_15;
    if (!var_12) {
        var_18 = wp::address(var_light_mode, var_1);
        var_22 = wp::load(var_18, var_light_mode, var_21);
        var_20 = (var_22 == var_19);
        var_12 = var_12 || var_20;
    }
    // invalid_target = is_target_light and (light_targetbodyid[lightid] < 0)                 <L 1186>
    var_23 = var_12;
    if (var_23) {
        var_24 = wp::address(var_light_targetbodyid, var_1);
        var_28 = wp::load(var_24, var_light_targetbodyid, var_27);
        var_26 = (var_28 < var_25);
        var_23 = var_23 && var_26;
    }
    // if invalid_target:                                                                     <L 1187>
    var_29 = wp::copy(var_23);
    if (var_29) {
        // bodyid = light_bodyid[lightid]                                                     <L 1188>
        var_30 = wp::address(var_light_bodyid, var_1);
        var_33 = wp::load(var_30, var_light_bodyid, var_32);
        var_31 = wp::copy(var_33);
        // xpos = xpos_in[worldid, bodyid]                                                    <L 1189>
        var_34 = wp::address(var_xpos_in, var_0, var_31);
        var_37 = wp::load(var_34, var_xpos_in, var_36);
        var_35 = wp::copy(var_37);
        // xquat = xquat_in[worldid, bodyid]                                                  <L 1190>
        var_38 = wp::address(var_xquat_in, var_0, var_31);
        var_41 = wp::load(var_38, var_xquat_in, var_40);
        var_39 = wp::copy(var_41);
        // light_xpos_out[worldid, lightid] = xpos + math.rot_vec_quat(light_pos[light_pos_id, lightid], xquat)       <L 1191>
        var_42 = wp::address(var_light_pos, var_6, var_1);
        var_45 = wp::load(var_42, var_light_pos, var_44);
        var_43 = rot_vec_quat_0(var_45, var_39);
        var_46 = wp::add(var_35, var_43);
        wp::array_store(var_light_xpos_out, var_0, var_1, var_46);
        // light_xdir_out[worldid, lightid] = math.rot_vec_quat(light_dir[light_dir_id, lightid], xquat)       <L 1192>
        var_47 = wp::address(var_light_dir, var_11, var_1);
        var_50 = wp::load(var_47, var_light_dir, var_49);
        var_48 = rot_vec_quat_0(var_50, var_39);
        wp::array_store(var_light_xdir_out, var_0, var_1, var_48);
        // return                                                                             <L 1193>
        return;
    }
    else {
        // elif light_mode[lightid] == CamLightType.TRACK:                                    <L 1194>
        var_51 = wp::address(var_light_mode, var_1);
        var_55 = wp::load(var_51, var_light_mode, var_54);
        var_53 = (var_55 == var_52);
        if (var_53) {
            // light_xdir_out[worldid, lightid] = light_dir0[worldid % light_dir0.shape[0], lightid]       <L 1195>
            var_56 = &(var_light_dir0.shape);
            var_59 = wp::load(var_56);
            var_58 = wp::extract(var_59, var_57);
            var_60 = wp::mod(var_0, var_58);
            var_61 = wp::address(var_light_dir0, var_60, var_1);
            var_64 = wp::load(var_61, var_light_dir0, var_63);
            var_62 = wp::copy(var_64);
            wp::array_store(var_light_xdir_out, var_0, var_1, var_62);
            // body_xpos = xpos_in[worldid, light_bodyid[lightid]]                            <L 1196>
            var_65 = wp::address(var_light_bodyid, var_1);
            var_67 = wp::load(var_65, var_light_bodyid, var_66);
            var_68 = wp::address(var_xpos_in, var_0, var_67);
            var_71 = wp::load(var_68, var_xpos_in, var_70);
            var_69 = wp::copy(var_71);
            // light_xpos_out[worldid, lightid] = body_xpos + light_pos0[worldid % light_pos0.shape[0], lightid]       <L 1197>
            var_72 = &(var_light_pos0.shape);
            var_75 = wp::load(var_72);
            var_74 = wp::extract(var_75, var_73);
            var_76 = wp::mod(var_0, var_74);
            var_77 = wp::address(var_light_pos0, var_76, var_1);
            var_80 = wp::load(var_77, var_light_pos0, var_79);
            var_78 = wp::add(var_69, var_80);
            wp::array_store(var_light_xpos_out, var_0, var_1, var_78);
        }
        else {
            // elif light_mode[lightid] == CamLightType.TRACKCOM:                             <L 1198>
            var_81 = wp::address(var_light_mode, var_1);
            var_85 = wp::load(var_81, var_light_mode, var_84);
            var_83 = (var_85 == var_82);
            if (var_83) {
                // light_xdir_out[worldid, lightid] = light_dir0[worldid % light_dir0.shape[0], lightid]       <L 1199>
                var_86 = &(var_light_dir0.shape);
                var_89 = wp::load(var_86);
                var_88 = wp::extract(var_89, var_87);
                var_90 = wp::mod(var_0, var_88);
                var_91 = wp::address(var_light_dir0, var_90, var_1);
                var_94 = wp::load(var_91, var_light_dir0, var_93);
                var_92 = wp::copy(var_94);
                wp::array_store(var_light_xdir_out, var_0, var_1, var_92);
                // light_xpos_out[worldid, lightid] = (                                       <L 1200>
                // subtree_com_in[worldid, light_bodyid[lightid]] + light_poscom0[worldid % light_poscom0.shape[0], lightid]       <L 1201>
                var_95 = wp::address(var_light_bodyid, var_1);
                var_97 = wp::load(var_95, var_light_bodyid, var_96);
                var_98 = wp::address(var_subtree_com_in, var_0, var_97);
                var_99 = &(var_light_poscom0.shape);
                var_102 = wp::load(var_99);
                var_101 = wp::extract(var_102, var_100);
                var_103 = wp::mod(var_0, var_101);
                var_104 = wp::address(var_light_poscom0, var_103, var_1);
                var_107 = wp::load(var_98, var_subtree_com_in, var_106);
                var_109 = wp::load(var_104, var_light_poscom0, var_108);
                var_105 = wp::add(var_107, var_109);
                // light_xpos_out[worldid, lightid] = (                                       <L 1200>
                wp::array_store(var_light_xpos_out, var_0, var_1, var_105);
            }
            else {
                // elif light_mode[lightid] == CamLightType.TARGETBODY or light_mode[lightid] == CamLightType.TARGETBODYCOM:       <L 1203>
                var_111 = wp::address(var_light_mode, var_1);
                var_115 = wp::load(var_111, var_light_mode, var_114);
                var_113 = (var_115 == var_112);
                var_110 = var_113;
                if (!var_110) {
                    var_116 = wp::address(var_light_mode, var_1);
                    var_120 = wp::load(var_116, var_light_mode, var_119);
                    var_118 = (var_120 == var_117);
                    var_110 = var_110 || var_118;
                }
                if (var_110) {
                    // bodyid = light_bodyid[lightid]                                         <L 1204>
                    var_121 = wp::address(var_light_bodyid, var_1);
                    var_124 = wp::load(var_121, var_light_bodyid, var_123);
                    var_122 = wp::copy(var_124);
                    // xpos = xpos_in[worldid, bodyid]                                        <L 1205>
                    var_125 = wp::address(var_xpos_in, var_0, var_122);
                    var_128 = wp::load(var_125, var_xpos_in, var_127);
                    var_126 = wp::copy(var_128);
                    // xquat = xquat_in[worldid, bodyid]                                      <L 1206>
                    var_129 = wp::address(var_xquat_in, var_0, var_122);
                    var_132 = wp::load(var_129, var_xquat_in, var_131);
                    var_130 = wp::copy(var_132);
                    // light_xpos_out[worldid, lightid] = xpos + math.rot_vec_quat(light_pos[light_pos_id, lightid], xquat)       <L 1207>
                    var_133 = wp::address(var_light_pos, var_6, var_1);
                    var_136 = wp::load(var_133, var_light_pos, var_135);
                    var_134 = rot_vec_quat_0(var_136, var_130);
                    var_137 = wp::add(var_126, var_134);
                    wp::array_store(var_light_xpos_out, var_0, var_1, var_137);
                    // pos = xpos_in[worldid, light_targetbodyid[lightid]]                    <L 1208>
                    var_138 = wp::address(var_light_targetbodyid, var_1);
                    var_140 = wp::load(var_138, var_light_targetbodyid, var_139);
                    var_141 = wp::address(var_xpos_in, var_0, var_140);
                    var_144 = wp::load(var_141, var_xpos_in, var_143);
                    var_142 = wp::copy(var_144);
                    // if light_mode[lightid] == CamLightType.TARGETBODYCOM:                  <L 1209>
                    var_145 = wp::address(var_light_mode, var_1);
                    var_149 = wp::load(var_145, var_light_mode, var_148);
                    var_147 = (var_149 == var_146);
                    if (var_147) {
                        // pos = subtree_com_in[worldid, light_targetbodyid[lightid]]         <L 1210>
                        var_150 = wp::address(var_light_targetbodyid, var_1);
                        var_152 = wp::load(var_150, var_light_targetbodyid, var_151);
                        var_153 = wp::address(var_subtree_com_in, var_0, var_152);
                        var_156 = wp::load(var_153, var_subtree_com_in, var_155);
                        var_154 = wp::copy(var_156);
                    }
                    var_157 = wp::where(var_147, var_154, var_142);
                    // light_xdir_out[worldid, lightid] = pos - light_xpos_out[worldid, lightid]       <L 1211>
                    var_158 = wp::address(var_light_xpos_out, var_0, var_1);
                    var_161 = wp::load(var_158, var_light_xpos_out, var_160);
                    var_159 = wp::sub(var_157, var_161);
                    wp::array_store(var_light_xdir_out, var_0, var_1, var_159);
                }
                else {
                    // bodyid = light_bodyid[lightid]                                         <L 1213>
                    var_162 = wp::address(var_light_bodyid, var_1);
                    var_165 = wp::load(var_162, var_light_bodyid, var_164);
                    var_163 = wp::copy(var_165);
                    // xpos = xpos_in[worldid, bodyid]                                        <L 1214>
                    var_166 = wp::address(var_xpos_in, var_0, var_163);
                    var_169 = wp::load(var_166, var_xpos_in, var_168);
                    var_167 = wp::copy(var_169);
                    // xquat = xquat_in[worldid, bodyid]                                      <L 1215>
                    var_170 = wp::address(var_xquat_in, var_0, var_163);
                    var_173 = wp::load(var_170, var_xquat_in, var_172);
                    var_171 = wp::copy(var_173);
                    // light_xpos_out[worldid, lightid] = xpos + math.rot_vec_quat(light_pos[light_pos_id, lightid], xquat)       <L 1216>
                    var_174 = wp::address(var_light_pos, var_6, var_1);
                    var_177 = wp::load(var_174, var_light_pos, var_176);
                    var_175 = rot_vec_quat_0(var_177, var_171);
                    var_178 = wp::add(var_167, var_175);
                    wp::array_store(var_light_xpos_out, var_0, var_1, var_178);
                    // light_xdir_out[worldid, lightid] = math.rot_vec_quat(light_dir[light_dir_id, lightid], xquat)       <L 1217>
                    var_179 = wp::address(var_light_dir, var_11, var_1);
                    var_182 = wp::load(var_179, var_light_dir, var_181);
                    var_180 = rot_vec_quat_0(var_182, var_171);
                    wp::array_store(var_light_xdir_out, var_0, var_1, var_180);
                }
                var_183 = wp::where(var_110, var_122, var_163);
                var_184 = wp::where(var_110, var_126, var_167);
                var_185 = wp::where(var_110, var_130, var_171);
            }
        }
    }
    var_186 = wp::where(var_29, var_31, var_183);
    var_187 = wp::where(var_29, var_35, var_184);
    var_188 = wp::where(var_29, var_39, var_185);
    // light_xdir_out[worldid, lightid] = wp.normalize(light_xdir_out[worldid, lightid])       <L 1219>
    var_189 = wp::address(var_light_xdir_out, var_0, var_1);
    var_192 = wp::load(var_189, var_light_xdir_out, var_191);
    var_190 = wp::normalize(var_192);
    wp::array_store(var_light_xdir_out, var_0, var_1, var_190);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _light_local_to_global_1966b84b_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__light_local_to_global_1966b84b *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _light_local_to_global_1966b84b_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _light_local_to_global_1966b84b_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _light_local_to_global_1966b84b_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__light_local_to_global_1966b84b *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _light_local_to_global_1966b84b_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _light_local_to_global_1966b84b_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__light_local_to_global_1966b84b *_wp_args)
{
    _light_local_to_global_1966b84b_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__qLD_scale_2273d28a {
    wp::array_t<wp::int32> M_rownnz;
    wp::array_t<wp::int32> M_rowadr;
    wp::array_t<wp::vec_t<3, wp::int32>> qLD_updates_;
    wp::array_t<wp::float32> L_in;
    wp::array_t<wp::float32> L_out;
};


template <bool wp_linear_contiguous>
static void _qLD_scale_2273d28a_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__qLD_scale_2273d28a *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_rownnz = _wp_args->M_rownnz;
    wp::array_t<wp::int32> var_M_rowadr = _wp_args->M_rowadr;
    wp::array_t<wp::vec_t<3, wp::int32>> var_qLD_updates_ = _wp_args->qLD_updates_;
    wp::array_t<wp::float32> var_L_in = _wp_args->L_in;
    wp::array_t<wp::float32> var_L_out = _wp_args->L_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::vec_t<3, wp::int32>* var_2;
    wp::vec_t<3, wp::int32> var_3;
    const wp::int32 var_4 = 1;
    wp::vec_t<3, wp::int32> var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    const wp::int32 var_8 = 2;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32* var_11;
    wp::int32 var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    const wp::int32 var_15 = 1;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::float32* var_19;
    wp::float32* var_20;
    wp::float32 var_21;
    const wp::int32 var_22 = 2;
    wp::float32 var_23;
    const wp::int32 var_24 = 2;
    wp::float32 var_25;
    //---------
    // forward
    // def _qLD_scale(                                                                        <L 1502>
    // worldid, nodeid = wp.tid()                                                             <L 1512>
    builtin_tid2d(var_0, var_1);
    // update = qLD_updates_[nodeid]                                                          <L 1513>
    var_2 = wp::address(var_qLD_updates_, var_1);
    var_5 = wp::load(var_2, var_qLD_updates_, var_4);
    var_3 = wp::copy(var_5);
    // k, Madr_ki = update[1], update[2]                                                      <L 1514>
    var_7 = wp::extract(var_3, var_6);
    var_9 = wp::extract(var_3, var_8);
    // diag_k = M_rowadr[k] + M_rownnz[k] - 1                                                 <L 1515>
    var_10 = wp::address(var_M_rowadr, var_7);
    var_11 = wp::address(var_M_rownnz, var_7);
    var_14 = wp::load(var_10, var_M_rowadr, var_13);
    var_16 = wp::load(var_11, var_M_rownnz, var_15);
    var_12 = wp::add(var_14, var_16);
    var_18 = wp::sub(var_12, var_17);
    // L_out[worldid, Madr_ki] = L_in[worldid, Madr_ki] / L_in[worldid, diag_k]               <L 1516>
    var_19 = wp::address(var_L_in, var_0, var_9);
    var_20 = wp::address(var_L_in, var_0, var_18);
    var_23 = wp::load(var_19, var_L_in, var_22);
    var_25 = wp::load(var_20, var_L_in, var_24);
    var_21 = wp::div(var_23, var_25);
    wp::array_store(var_L_out, var_0, var_9, var_21);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _qLD_scale_2273d28a_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__qLD_scale_2273d28a *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _qLD_scale_2273d28a_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _qLD_scale_2273d28a_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _qLD_scale_2273d28a_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__qLD_scale_2273d28a *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _qLD_scale_2273d28a_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _qLD_scale_2273d28a_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__qLD_scale_2273d28a *_wp_args)
{
    _qLD_scale_2273d28a_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__compute_body_matrices_27760750 {
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> xmat_out;
};


template <bool wp_linear_contiguous>
static void _compute_body_matrices_27760750_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__compute_body_matrices_27760750 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_out = _wp_args->xmat_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::quat_t<wp::float32>* var_2;
    wp::mat_t<3, 3, wp::float32> var_3;
    const wp::int32 var_4 = 2;
    wp::quat_t<wp::float32> var_5;
    //---------
    // forward
    // def _compute_body_matrices(                                                            <L 176>
    // worldid, bodyid = wp.tid()                                                             <L 182>
    builtin_tid2d(var_0, var_1);
    // xmat_out[worldid, bodyid] = math.quat_to_mat(xquat_in[worldid, bodyid])                <L 183>
    var_2 = wp::address(var_xquat_in, var_0, var_1);
    var_5 = wp::load(var_2, var_xquat_in, var_4);
    var_3 = quat_to_mat_0(var_5);
    wp::array_store(var_xmat_out, var_0, var_1, var_3);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _compute_body_matrices_27760750_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__compute_body_matrices_27760750 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _compute_body_matrices_27760750_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _compute_body_matrices_27760750_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _compute_body_matrices_27760750_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__compute_body_matrices_27760750 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _compute_body_matrices_27760750_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _compute_body_matrices_27760750_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__compute_body_matrices_27760750 *_wp_args)
{
    _compute_body_matrices_27760750_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__qLDiag_div_3444613a {
    wp::array_t<wp::int32> M_rownnz;
    wp::array_t<wp::int32> M_rowadr;
    wp::array_t<wp::float32> L_in;
    wp::array_t<wp::float32> D_out;
};


template <bool wp_linear_contiguous>
static void _qLDiag_div_3444613a_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__qLDiag_div_3444613a *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_rownnz = _wp_args->M_rownnz;
    wp::array_t<wp::int32> var_M_rowadr = _wp_args->M_rowadr;
    wp::array_t<wp::float32> var_L_in = _wp_args->L_in;
    wp::array_t<wp::float32> var_D_out = _wp_args->D_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    const wp::int32 var_5 = 1;
    wp::int32 var_6;
    const wp::int32 var_7 = 1;
    wp::int32 var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    const wp::float32 var_11 = 1.0;
    wp::float32* var_12;
    wp::float32 var_13;
    const wp::int32 var_14 = 2;
    wp::float32 var_15;
    //---------
    // forward
    // def _qLDiag_div(                                                                       <L 1520>
    // worldid, dofid = wp.tid()                                                              <L 1529>
    builtin_tid2d(var_0, var_1);
    // diag_i = M_rowadr[dofid] + M_rownnz[dofid] - 1  # Address of diagonal element of i       <L 1530>
    var_2 = wp::address(var_M_rowadr, var_1);
    var_3 = wp::address(var_M_rownnz, var_1);
    var_6 = wp::load(var_2, var_M_rowadr, var_5);
    var_8 = wp::load(var_3, var_M_rownnz, var_7);
    var_4 = wp::add(var_6, var_8);
    var_10 = wp::sub(var_4, var_9);
    // D_out[worldid, dofid] = 1.0 / L_in[worldid, diag_i]                                    <L 1531>
    var_12 = wp::address(var_L_in, var_0, var_10);
    var_15 = wp::load(var_12, var_L_in, var_14);
    var_13 = wp::div(var_11, var_15);
    wp::array_store(var_D_out, var_0, var_1, var_13);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _qLDiag_div_3444613a_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__qLDiag_div_3444613a *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _qLDiag_div_3444613a_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _qLDiag_div_3444613a_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _qLDiag_div_3444613a_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__qLDiag_div_3444613a *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _qLDiag_div_3444613a_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _qLDiag_div_3444613a_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__qLDiag_div_3444613a *_wp_args)
{
    _qLDiag_div_3444613a_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cdof_3e73eb78 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> jnt_type;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::int32> jnt_bodyid;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> xanchor_in;
    wp::array_t<wp::vec_t<3, wp::float32>> xaxis_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_out;
};


template <bool wp_linear_contiguous>
static void _cdof_3e73eb78_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cdof_3e73eb78 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_jnt_type = _wp_args->jnt_type;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::int32> var_jnt_bodyid = _wp_args->jnt_bodyid;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in = _wp_args->xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xanchor_in = _wp_args->xanchor_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xaxis_in = _wp_args->xaxis_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_out = _wp_args->cdof_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::vec_t<3, wp::float32>* var_14;
    wp::vec_t<3, wp::float32> var_15;
    const wp::int32 var_16 = 2;
    wp::vec_t<3, wp::float32> var_17;
    wp::mat_t<3, 3, wp::float32>* var_18;
    wp::mat_t<3, 3, wp::float32> var_19;
    const wp::int32 var_20 = 2;
    wp::mat_t<3, 3, wp::float32> var_21;
    wp::int32* var_22;
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    wp::vec_t<3, wp::float32>* var_25;
    wp::vec_t<3, wp::float32>* var_26;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 2;
    wp::vec_t<3, wp::float32> var_29;
    const wp::int32 var_30 = 2;
    wp::vec_t<3, wp::float32> var_31;
    wp::array_t<wp::vec_t<6, wp::float32>> var_32;
    const wp::int32 var_33 = 0;
    bool var_34;
    const wp::float32 var_35 = 0.0;
    const wp::float32 var_36 = 0.0;
    const wp::float32 var_37 = 0.0;
    const wp::float32 var_38 = 1.0;
    const wp::float32 var_39 = 0.0;
    const wp::float32 var_40 = 0.0;
    wp::vec_t<6, wp::float32> var_41;
    const wp::int32 var_42 = 0;
    wp::int32 var_43;
    const wp::float32 var_44 = 0.0;
    const wp::float32 var_45 = 0.0;
    const wp::float32 var_46 = 0.0;
    const wp::float32 var_47 = 0.0;
    const wp::float32 var_48 = 1.0;
    const wp::float32 var_49 = 0.0;
    wp::vec_t<6, wp::float32> var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    const wp::float32 var_53 = 0.0;
    const wp::float32 var_54 = 0.0;
    const wp::float32 var_55 = 0.0;
    const wp::float32 var_56 = 0.0;
    const wp::float32 var_57 = 0.0;
    const wp::float32 var_58 = 1.0;
    wp::vec_t<6, wp::float32> var_59;
    const wp::int32 var_60 = 2;
    wp::int32 var_61;
    const wp::int32 var_62 = 0;
    wp::vec_t<3, wp::float32> var_63;
    const wp::int32 var_64 = 0;
    wp::vec_t<3, wp::float32> var_65;
    wp::vec_t<3, wp::float32> var_66;
    wp::vec_t<6, wp::float32> var_67;
    const wp::int32 var_68 = 3;
    wp::int32 var_69;
    const wp::int32 var_70 = 1;
    wp::vec_t<3, wp::float32> var_71;
    const wp::int32 var_72 = 1;
    wp::vec_t<3, wp::float32> var_73;
    wp::vec_t<3, wp::float32> var_74;
    wp::vec_t<6, wp::float32> var_75;
    const wp::int32 var_76 = 4;
    wp::int32 var_77;
    const wp::int32 var_78 = 2;
    wp::vec_t<3, wp::float32> var_79;
    const wp::int32 var_80 = 2;
    wp::vec_t<3, wp::float32> var_81;
    wp::vec_t<3, wp::float32> var_82;
    wp::vec_t<6, wp::float32> var_83;
    const wp::int32 var_84 = 5;
    wp::int32 var_85;
    const wp::int32 var_86 = 1;
    bool var_87;
    const wp::int32 var_88 = 0;
    wp::vec_t<3, wp::float32> var_89;
    const wp::int32 var_90 = 0;
    wp::vec_t<3, wp::float32> var_91;
    wp::vec_t<3, wp::float32> var_92;
    wp::vec_t<6, wp::float32> var_93;
    const wp::int32 var_94 = 0;
    wp::int32 var_95;
    const wp::int32 var_96 = 1;
    wp::vec_t<3, wp::float32> var_97;
    const wp::int32 var_98 = 1;
    wp::vec_t<3, wp::float32> var_99;
    wp::vec_t<3, wp::float32> var_100;
    wp::vec_t<6, wp::float32> var_101;
    const wp::int32 var_102 = 1;
    wp::int32 var_103;
    const wp::int32 var_104 = 2;
    wp::vec_t<3, wp::float32> var_105;
    const wp::int32 var_106 = 2;
    wp::vec_t<3, wp::float32> var_107;
    wp::vec_t<3, wp::float32> var_108;
    wp::vec_t<6, wp::float32> var_109;
    const wp::int32 var_110 = 2;
    wp::int32 var_111;
    const wp::int32 var_112 = 2;
    bool var_113;
    const wp::float32 var_114 = 0.0;
    wp::vec_t<3, wp::float32> var_115;
    wp::vec_t<6, wp::float32> var_116;
    const wp::int32 var_117 = 3;
    bool var_118;
    wp::vec_t<3, wp::float32> var_119;
    wp::vec_t<6, wp::float32> var_120;
    //---------
    // forward
    // def _cdof(                                                                             <L 1018>
    // worldid, jntid = wp.tid()                                                              <L 1032>
    builtin_tid2d(var_0, var_1);
    // bodyid = jnt_bodyid[jntid]                                                             <L 1033>
    var_2 = wp::address(var_jnt_bodyid, var_1);
    var_5 = wp::load(var_2, var_jnt_bodyid, var_4);
    var_3 = wp::copy(var_5);
    // dofid = jnt_dofadr[jntid]                                                              <L 1034>
    var_6 = wp::address(var_jnt_dofadr, var_1);
    var_9 = wp::load(var_6, var_jnt_dofadr, var_8);
    var_7 = wp::copy(var_9);
    // jnt_type_ = jnt_type[jntid]                                                            <L 1035>
    var_10 = wp::address(var_jnt_type, var_1);
    var_13 = wp::load(var_10, var_jnt_type, var_12);
    var_11 = wp::copy(var_13);
    // xaxis = xaxis_in[worldid, jntid]                                                       <L 1036>
    var_14 = wp::address(var_xaxis_in, var_0, var_1);
    var_17 = wp::load(var_14, var_xaxis_in, var_16);
    var_15 = wp::copy(var_17);
    // xmat = wp.transpose(xmat_in[worldid, bodyid])                                          <L 1037>
    var_18 = wp::address(var_xmat_in, var_0, var_3);
    var_21 = wp::load(var_18, var_xmat_in, var_20);
    var_19 = wp::transpose(var_21);
    // offset = subtree_com_in[worldid, body_rootid[bodyid]] - xanchor_in[worldid, jntid]       <L 1040>
    var_22 = wp::address(var_body_rootid, var_3);
    var_24 = wp::load(var_22, var_body_rootid, var_23);
    var_25 = wp::address(var_subtree_com_in, var_0, var_24);
    var_26 = wp::address(var_xanchor_in, var_0, var_1);
    var_29 = wp::load(var_25, var_subtree_com_in, var_28);
    var_31 = wp::load(var_26, var_xanchor_in, var_30);
    var_27 = wp::sub(var_29, var_31);
    // res = cdof_out[worldid]                                                                <L 1042>
    var_32 = wp::view(var_cdof_out, var_0);
    // if jnt_type_ == JointType.FREE:                                                        <L 1043>
    var_34 = (var_11 == var_33);
    if (var_34) {
        // res[dofid + 0] = wp.spatial_vector(0.0, 0.0, 0.0, 1.0, 0.0, 0.0)                   <L 1044>
        var_41 = wp::vec_t<6, wp::float32>({var_35, var_36, var_37, var_38, var_39, var_40});
        var_43 = wp::add(var_7, var_42);
        wp::array_store(var_32, var_43, var_41);
        // res[dofid + 1] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 1.0, 0.0)                   <L 1045>
        var_50 = wp::vec_t<6, wp::float32>({var_44, var_45, var_46, var_47, var_48, var_49});
        var_52 = wp::add(var_7, var_51);
        wp::array_store(var_32, var_52, var_50);
        // res[dofid + 2] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 1.0)                   <L 1046>
        var_59 = wp::vec_t<6, wp::float32>({var_53, var_54, var_55, var_56, var_57, var_58});
        var_61 = wp::add(var_7, var_60);
        wp::array_store(var_32, var_61, var_59);
        // res[dofid + 3] = wp.spatial_vector(xmat[0], wp.cross(xmat[0], offset))             <L 1048>
        var_63 = wp::extract(var_19, var_62);
        var_65 = wp::extract(var_19, var_64);
        var_66 = wp::cross(var_65, var_27);
        var_67 = wp::vec_t<6, wp::float32>(var_63, var_66);
        var_69 = wp::add(var_7, var_68);
        wp::array_store(var_32, var_69, var_67);
        // res[dofid + 4] = wp.spatial_vector(xmat[1], wp.cross(xmat[1], offset))             <L 1049>
        var_71 = wp::extract(var_19, var_70);
        var_73 = wp::extract(var_19, var_72);
        var_74 = wp::cross(var_73, var_27);
        var_75 = wp::vec_t<6, wp::float32>(var_71, var_74);
        var_77 = wp::add(var_7, var_76);
        wp::array_store(var_32, var_77, var_75);
        // res[dofid + 5] = wp.spatial_vector(xmat[2], wp.cross(xmat[2], offset))             <L 1050>
        var_79 = wp::extract(var_19, var_78);
        var_81 = wp::extract(var_19, var_80);
        var_82 = wp::cross(var_81, var_27);
        var_83 = wp::vec_t<6, wp::float32>(var_79, var_82);
        var_85 = wp::add(var_7, var_84);
        wp::array_store(var_32, var_85, var_83);
    }
    else {
        // elif jnt_type_ == JointType.BALL:  # ball                                          <L 1051>
        var_87 = (var_11 == var_86);
        if (var_87) {
            // res[dofid + 0] = wp.spatial_vector(xmat[0], wp.cross(xmat[0], offset))         <L 1053>
            var_89 = wp::extract(var_19, var_88);
            var_91 = wp::extract(var_19, var_90);
            var_92 = wp::cross(var_91, var_27);
            var_93 = wp::vec_t<6, wp::float32>(var_89, var_92);
            var_95 = wp::add(var_7, var_94);
            wp::array_store(var_32, var_95, var_93);
            // res[dofid + 1] = wp.spatial_vector(xmat[1], wp.cross(xmat[1], offset))         <L 1054>
            var_97 = wp::extract(var_19, var_96);
            var_99 = wp::extract(var_19, var_98);
            var_100 = wp::cross(var_99, var_27);
            var_101 = wp::vec_t<6, wp::float32>(var_97, var_100);
            var_103 = wp::add(var_7, var_102);
            wp::array_store(var_32, var_103, var_101);
            // res[dofid + 2] = wp.spatial_vector(xmat[2], wp.cross(xmat[2], offset))         <L 1055>
            var_105 = wp::extract(var_19, var_104);
            var_107 = wp::extract(var_19, var_106);
            var_108 = wp::cross(var_107, var_27);
            var_109 = wp::vec_t<6, wp::float32>(var_105, var_108);
            var_111 = wp::add(var_7, var_110);
            wp::array_store(var_32, var_111, var_109);
        }
        else {
            // elif jnt_type_ == JointType.SLIDE:                                             <L 1056>
            var_113 = (var_11 == var_112);
            if (var_113) {
                // res[dofid] = wp.spatial_vector(wp.vec3(0.0), xaxis)                        <L 1057>
                var_115 = wp::vec_t<3, wp::float32>(var_114);
                var_116 = wp::vec_t<6, wp::float32>(var_115, var_15);
                wp::array_store(var_32, var_7, var_116);
            }
            else {
                // elif jnt_type_ == JointType.HINGE:  # hinge                                <L 1058>
                var_118 = (var_11 == var_117);
                if (var_118) {
                    // res[dofid] = wp.spatial_vector(xaxis, wp.cross(xaxis, offset))         <L 1059>
                    var_119 = wp::cross(var_15, var_27);
                    var_120 = wp::vec_t<6, wp::float32>(var_15, var_119);
                    wp::array_store(var_32, var_7, var_120);
                }
            }
        }
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cdof_3e73eb78_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cdof_3e73eb78 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cdof_3e73eb78_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cdof_3e73eb78_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cdof_3e73eb78_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cdof_3e73eb78 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cdof_3e73eb78_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cdof_3e73eb78_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cdof_3e73eb78 *_wp_args)
{
    _cdof_3e73eb78_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__qfrc_bias_4085b6de {
    wp::array_t<wp::int32> dof_bodyid;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_int_in;
    wp::array_t<wp::float32> qfrc_bias_out;
};


template <bool wp_linear_contiguous>
static void _qfrc_bias_4085b6de_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__qfrc_bias_4085b6de *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_dof_bodyid = _wp_args->dof_bodyid;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_int_in = _wp_args->cfrc_int_in;
    wp::array_t<wp::float32> var_qfrc_bias_out = _wp_args->qfrc_bias_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::vec_t<6, wp::float32>* var_6;
    wp::vec_t<6, wp::float32>* var_7;
    wp::float32 var_8;
    const wp::int32 var_9 = 2;
    wp::vec_t<6, wp::float32> var_10;
    const wp::int32 var_11 = 2;
    wp::vec_t<6, wp::float32> var_12;
    //---------
    // forward
    // def _qfrc_bias(                                                                        <L 1829>
    // worldid, dofid = wp.tid()                                                              <L 1838>
    builtin_tid2d(var_0, var_1);
    // bodyid = dof_bodyid[dofid]                                                             <L 1839>
    var_2 = wp::address(var_dof_bodyid, var_1);
    var_5 = wp::load(var_2, var_dof_bodyid, var_4);
    var_3 = wp::copy(var_5);
    // qfrc_bias_out[worldid, dofid] = wp.dot(cdof_in[worldid, dofid], cfrc_int_in[worldid, bodyid])       <L 1840>
    var_6 = wp::address(var_cdof_in, var_0, var_1);
    var_7 = wp::address(var_cfrc_int_in, var_0, var_3);
    var_10 = wp::load(var_6, var_cdof_in, var_9);
    var_12 = wp::load(var_7, var_cfrc_int_in, var_11);
    var_8 = wp::dot(var_10, var_12);
    wp::array_store(var_qfrc_bias_out, var_0, var_1, var_8);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _qfrc_bias_4085b6de_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_bias_4085b6de *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _qfrc_bias_4085b6de_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _qfrc_bias_4085b6de_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _qfrc_bias_4085b6de_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_bias_4085b6de *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _qfrc_bias_4085b6de_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _qfrc_bias_4085b6de_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_bias_4085b6de *_wp_args)
{
    _qfrc_bias_4085b6de_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__spatial_tendon_wrap_4677f9af {
    wp::int32 ntendon;
    wp::array_t<wp::int32> tendon_type;
    wp::array_t<wp::int32> tendon_adr;
    wp::array_t<wp::int32> tendon_num;
    wp::array_t<wp::int32> wrap_type;
    wp::array_t<wp::int32> wrap_objid;
    wp::array_t<wp::vec_t<3, wp::float32>> site_xpos_in;
    wp::array_t<wp::vec_t<6, wp::float32>> wrap_geom_xpos_in;
    wp::array_t<wp::int32> ten_wrapadr_out;
    wp::array_t<wp::int32> ten_wrapnum_out;
    wp::array_t<wp::vec_t<2, wp::int32>> wrap_obj_out;
    wp::array_t<wp::vec_t<6, wp::float32>> wrap_xpos_out;
};


template <bool wp_linear_contiguous>
static void _spatial_tendon_wrap_4677f9af_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__spatial_tendon_wrap_4677f9af *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_ntendon = _wp_args->ntendon;
    wp::array_t<wp::int32> var_tendon_type = _wp_args->tendon_type;
    wp::array_t<wp::int32> var_tendon_adr = _wp_args->tendon_adr;
    wp::array_t<wp::int32> var_tendon_num = _wp_args->tendon_num;
    wp::array_t<wp::int32> var_wrap_type = _wp_args->wrap_type;
    wp::array_t<wp::int32> var_wrap_objid = _wp_args->wrap_objid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_site_xpos_in = _wp_args->site_xpos_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_wrap_geom_xpos_in = _wp_args->wrap_geom_xpos_in;
    wp::array_t<wp::int32> var_ten_wrapadr_out = _wp_args->ten_wrapadr_out;
    wp::array_t<wp::int32> var_ten_wrapnum_out = _wp_args->ten_wrapnum_out;
    wp::array_t<wp::vec_t<2, wp::int32>> var_wrap_obj_out = _wp_args->wrap_obj_out;
    wp::array_t<wp::vec_t<6, wp::float32>> var_wrap_xpos_out = _wp_args->wrap_xpos_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    wp::int32 var_2;
    const wp::int32 var_3 = 0;
    wp::int32 var_4;
    wp::range_t var_5;
    wp::int32 var_6;
    wp::int32* var_7;
    const wp::int32 var_8 = 0;
    bool var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    const wp::int32 var_20 = 0;
    wp::int32 var_21;
    const wp::int32 var_22 = 0;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    bool var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 0;
    wp::int32 var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::int32* var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    wp::int32 var_40;
    wp::int32 var_41;
    const wp::int32 var_42 = 0;
    wp::int32 var_43;
    wp::int32* var_44;
    wp::int32 var_45;
    const wp::int32 var_46 = 1;
    wp::int32 var_47;
    wp::int32 var_48;
    const wp::int32 var_49 = 1;
    wp::int32 var_50;
    wp::int32* var_51;
    wp::int32 var_52;
    const wp::int32 var_53 = 1;
    wp::int32 var_54;
    const wp::int32 var_55 = 2;
    bool var_56;
    bool var_57;
    const wp::int32 var_58 = 2;
    bool var_59;
    bool var_60;
    const wp::int32 var_61 = 2;
    wp::int32 var_62;
    const wp::int32 var_63 = 2;
    wp::int32 var_64;
    const wp::float32 var_65 = 0.0;
    wp::vec_t<6, wp::float32>* var_66;
    const wp::int32 var_67 = 3;
    wp::int32 var_68;
    const wp::int32 var_69 = 0;
    wp::int32 var_70;
    const wp::float32 var_71 = 0.0;
    wp::vec_t<6, wp::float32>* var_72;
    const wp::int32 var_73 = 3;
    wp::int32 var_74;
    const wp::int32 var_75 = 1;
    wp::int32 var_76;
    const wp::float32 var_77 = 0.0;
    wp::vec_t<6, wp::float32>* var_78;
    const wp::int32 var_79 = 3;
    wp::int32 var_80;
    const wp::int32 var_81 = 2;
    wp::int32 var_82;
    const wp::int32 var_83 = -2;
    wp::vec_t<2, wp::int32>* var_84;
    const wp::int32 var_85 = 1;
    wp::int32 var_86;
    const wp::int32 var_87 = 1;
    wp::int32 var_88;
    wp::int32 var_89;
    wp::int32 var_90;
    const wp::int32 var_91 = 1;
    wp::int32 var_92;
    wp::vec_t<3, wp::float32>* var_93;
    wp::vec_t<3, wp::float32> var_94;
    const wp::int32 var_95 = 2;
    wp::vec_t<3, wp::float32> var_96;
    bool var_97;
    const wp::int32 var_98 = 4;
    bool var_99;
    const wp::int32 var_100 = 5;
    bool var_101;
    wp::vec_t<6, wp::float32>* var_102;
    wp::vec_t<6, wp::float32> var_103;
    const wp::int32 var_104 = 2;
    wp::vec_t<6, wp::float32> var_105;
    wp::vec_t<3, wp::float32> var_106;
    const wp::int32 var_107 = 1;
    wp::int32 var_108;
    wp::int32 var_109;
    wp::int32 var_110;
    const wp::int32 var_111 = 2;
    wp::int32 var_112;
    wp::int32* var_113;
    wp::int32 var_114;
    const wp::int32 var_115 = 1;
    wp::int32 var_116;
    wp::float32 var_117;
    const wp::float32 var_118 = 10000000000.0;
    bool var_119;
    wp::vec_t<3, wp::float32> var_120;
    wp::vec_t<3, wp::float32>* var_121;
    wp::vec_t<3, wp::float32> var_122;
    const wp::int32 var_123 = 2;
    wp::vec_t<3, wp::float32> var_124;
    const wp::int32 var_125 = 0;
    wp::int32 var_126;
    const wp::int32 var_127 = 2;
    wp::int32 var_128;
    const wp::int32 var_129 = 0;
    wp::int32 var_130;
    const wp::int32 var_131 = 2;
    wp::int32 var_132;
    const wp::int32 var_133 = 1;
    wp::int32 var_134;
    const wp::int32 var_135 = 2;
    wp::int32 var_136;
    const wp::int32 var_137 = 1;
    wp::int32 var_138;
    const wp::int32 var_139 = 2;
    wp::int32 var_140;
    const wp::int32 var_141 = 2;
    wp::int32 var_142;
    const wp::int32 var_143 = 2;
    wp::int32 var_144;
    const wp::int32 var_145 = 2;
    wp::int32 var_146;
    const wp::int32 var_147 = 2;
    wp::int32 var_148;
    const wp::int32 var_149 = 3;
    wp::int32 var_150;
    const wp::int32 var_151 = 2;
    wp::int32 var_152;
    const wp::int32 var_153 = 3;
    wp::int32 var_154;
    const wp::int32 var_155 = 2;
    wp::int32 var_156;
    const wp::int32 var_157 = 0;
    wp::float32 var_158;
    wp::vec_t<6, wp::float32>* var_159;
    const wp::int32 var_160 = 3;
    wp::int32 var_161;
    const wp::int32 var_162 = 0;
    wp::int32 var_163;
    const wp::int32 var_164 = 1;
    wp::float32 var_165;
    wp::vec_t<6, wp::float32>* var_166;
    const wp::int32 var_167 = 3;
    wp::int32 var_168;
    const wp::int32 var_169 = 1;
    wp::int32 var_170;
    const wp::int32 var_171 = 2;
    wp::float32 var_172;
    wp::vec_t<6, wp::float32>* var_173;
    const wp::int32 var_174 = 3;
    wp::int32 var_175;
    const wp::int32 var_176 = 2;
    wp::int32 var_177;
    const wp::int32 var_178 = 0;
    wp::float32 var_179;
    wp::vec_t<6, wp::float32>* var_180;
    const wp::int32 var_181 = 3;
    wp::int32 var_182;
    const wp::int32 var_183 = 0;
    wp::int32 var_184;
    const wp::int32 var_185 = 1;
    wp::float32 var_186;
    wp::vec_t<6, wp::float32>* var_187;
    const wp::int32 var_188 = 3;
    wp::int32 var_189;
    const wp::int32 var_190 = 1;
    wp::int32 var_191;
    const wp::int32 var_192 = 2;
    wp::float32 var_193;
    wp::vec_t<6, wp::float32>* var_194;
    const wp::int32 var_195 = 3;
    wp::int32 var_196;
    const wp::int32 var_197 = 2;
    wp::int32 var_198;
    const wp::int32 var_199 = 0;
    wp::float32 var_200;
    wp::vec_t<6, wp::float32>* var_201;
    const wp::int32 var_202 = 3;
    wp::int32 var_203;
    const wp::int32 var_204 = 0;
    wp::int32 var_205;
    const wp::int32 var_206 = 1;
    wp::float32 var_207;
    wp::vec_t<6, wp::float32>* var_208;
    const wp::int32 var_209 = 3;
    wp::int32 var_210;
    const wp::int32 var_211 = 1;
    wp::int32 var_212;
    const wp::int32 var_213 = 2;
    wp::float32 var_214;
    wp::vec_t<6, wp::float32>* var_215;
    const wp::int32 var_216 = 3;
    wp::int32 var_217;
    const wp::int32 var_218 = 2;
    wp::int32 var_219;
    const wp::int32 var_220 = 0;
    wp::float32 var_221;
    wp::vec_t<6, wp::float32>* var_222;
    const wp::int32 var_223 = 3;
    wp::int32 var_224;
    const wp::int32 var_225 = 0;
    wp::int32 var_226;
    const wp::int32 var_227 = 1;
    wp::float32 var_228;
    wp::vec_t<6, wp::float32>* var_229;
    const wp::int32 var_230 = 3;
    wp::int32 var_231;
    const wp::int32 var_232 = 1;
    wp::int32 var_233;
    const wp::int32 var_234 = 2;
    wp::float32 var_235;
    wp::vec_t<6, wp::float32>* var_236;
    const wp::int32 var_237 = 3;
    wp::int32 var_238;
    const wp::int32 var_239 = 2;
    wp::int32 var_240;
    const wp::int32 var_241 = -1;
    wp::vec_t<2, wp::int32>* var_242;
    wp::vec_t<2, wp::int32>* var_243;
    wp::vec_t<2, wp::int32>* var_244;
    const wp::int32 var_245 = 3;
    wp::int32 var_246;
    const wp::int32 var_247 = 3;
    wp::int32 var_248;
    const wp::int32 var_249 = 2;
    wp::int32 var_250;
    const wp::int32 var_251 = 0;
    wp::int32 var_252;
    const wp::int32 var_253 = 2;
    wp::int32 var_254;
    const wp::int32 var_255 = 0;
    wp::int32 var_256;
    const wp::int32 var_257 = 2;
    wp::int32 var_258;
    const wp::int32 var_259 = 0;
    wp::float32 var_260;
    wp::vec_t<6, wp::float32>* var_261;
    const wp::int32 var_262 = 3;
    wp::int32 var_263;
    const wp::int32 var_264 = 0;
    wp::int32 var_265;
    const wp::int32 var_266 = 1;
    wp::float32 var_267;
    wp::vec_t<6, wp::float32>* var_268;
    const wp::int32 var_269 = 3;
    wp::int32 var_270;
    const wp::int32 var_271 = 1;
    wp::int32 var_272;
    const wp::int32 var_273 = 2;
    wp::float32 var_274;
    wp::vec_t<6, wp::float32>* var_275;
    const wp::int32 var_276 = 3;
    wp::int32 var_277;
    const wp::int32 var_278 = 2;
    wp::int32 var_279;
    const wp::int32 var_280 = -1;
    wp::vec_t<2, wp::int32>* var_281;
    const wp::int32 var_282 = 1;
    wp::int32 var_283;
    const wp::int32 var_284 = 1;
    wp::int32 var_285;
    const wp::int32 var_286 = 2;
    wp::int32 var_287;
    wp::int32 var_288;
    wp::int32 var_289;
    wp::int32 var_290;
    wp::int32 var_291;
    wp::int32 var_292;
    const wp::int32 var_293 = 0;
    wp::int32 var_294;
    const wp::int32 var_295 = 2;
    wp::int32 var_296;
    const wp::int32 var_297 = 0;
    wp::int32 var_298;
    const wp::int32 var_299 = 2;
    wp::int32 var_300;
    const wp::int32 var_301 = 0;
    wp::float32 var_302;
    wp::vec_t<6, wp::float32>* var_303;
    const wp::int32 var_304 = 3;
    wp::int32 var_305;
    const wp::int32 var_306 = 0;
    wp::int32 var_307;
    const wp::int32 var_308 = 1;
    wp::float32 var_309;
    wp::vec_t<6, wp::float32>* var_310;
    const wp::int32 var_311 = 3;
    wp::int32 var_312;
    const wp::int32 var_313 = 1;
    wp::int32 var_314;
    const wp::int32 var_315 = 2;
    wp::float32 var_316;
    wp::vec_t<6, wp::float32>* var_317;
    const wp::int32 var_318 = 3;
    wp::int32 var_319;
    const wp::int32 var_320 = 2;
    wp::int32 var_321;
    const wp::int32 var_322 = -1;
    wp::vec_t<2, wp::int32>* var_323;
    const wp::int32 var_324 = 1;
    wp::int32 var_325;
    const wp::int32 var_326 = 1;
    wp::int32 var_327;
    const wp::int32 var_328 = 1;
    wp::int32 var_329;
    wp::int32 var_330;
    wp::int32 var_331;
    wp::int32 var_332;
    wp::int32 var_333;
    wp::int32 var_334;
    wp::int32 var_335;
    wp::int32 var_336;
    wp::int32 var_337;
    const wp::int32 var_338 = 1;
    wp::int32 var_339;
    wp::shape_t* var_340;
    const wp::int32 var_341 = 0;
    wp::int32 var_342;
    wp::shape_t var_343;
    bool var_344;
    wp::int32 var_345;
    const wp::int32 var_346 = 1;
    wp::int32 var_347;
    wp::int32* var_348;
    const wp::int32 var_349 = 2;
    bool var_350;
    const wp::int32 var_351 = 1;
    wp::int32 var_352;
    const bool var_353 = false;
    bool var_354;
    bool var_355;
    const wp::int32 var_356 = 1;
    wp::int32 var_357;
    bool var_358;
    const wp::int32 var_359 = 0;
    wp::int32 var_360;
    const wp::int32 var_361 = 2;
    wp::int32 var_362;
    const wp::int32 var_363 = 0;
    wp::int32 var_364;
    const wp::int32 var_365 = 2;
    wp::int32 var_366;
    wp::vec_t<3, wp::float32>* var_367;
    wp::vec_t<3, wp::float32> var_368;
    const wp::int32 var_369 = 2;
    wp::vec_t<3, wp::float32> var_370;
    const wp::int32 var_371 = 0;
    wp::float32 var_372;
    wp::vec_t<6, wp::float32>* var_373;
    const wp::int32 var_374 = 3;
    wp::int32 var_375;
    const wp::int32 var_376 = 0;
    wp::int32 var_377;
    const wp::int32 var_378 = 1;
    wp::float32 var_379;
    wp::vec_t<6, wp::float32>* var_380;
    const wp::int32 var_381 = 3;
    wp::int32 var_382;
    const wp::int32 var_383 = 1;
    wp::int32 var_384;
    const wp::int32 var_385 = 2;
    wp::float32 var_386;
    wp::vec_t<6, wp::float32>* var_387;
    const wp::int32 var_388 = 3;
    wp::int32 var_389;
    const wp::int32 var_390 = 2;
    wp::int32 var_391;
    const wp::int32 var_392 = -1;
    wp::vec_t<2, wp::int32>* var_393;
    const wp::int32 var_394 = 1;
    wp::int32 var_395;
    const wp::int32 var_396 = 1;
    wp::int32 var_397;
    wp::int32 var_398;
    wp::int32 var_399;
    wp::vec_t<3, wp::float32> var_400;
    wp::int32 var_401;
    wp::int32 var_402;
    //---------
    // forward
    // def _spatial_tendon_wrap(                                                              <L 5063>
    // worldid = wp.tid()                                                                     <L 5081>
    var_0 = builtin_tid1d();
    // wrapcount = int(0)                                                                     <L 5083>
    var_2 = wp::int(var_1);
    // wrapgeomid = int(0)                                                                    <L 5084>
    var_4 = wp::int(var_3);
    // for i in range(ntendon):                                                               <L 5085>
    var_5 = wp::range(var_ntendon);
    start_for_0:;
        if (iter_cmp(var_5) == 0) goto end_for_0;
        var_6 = wp::iter_next(var_5);
        // ten_wrapadr_out[worldid, i] = wrapcount                                            <L 5086>
        wp::array_store(var_ten_wrapadr_out, var_0, var_6, var_2);
        // if tendon_type[i] == TendonType.FIXED:                                             <L 5089>
        var_7 = wp::address(var_tendon_type, var_6);
        var_11 = wp::load(var_7, var_tendon_type, var_10);
        var_9 = (var_11 == var_8);
        if (var_9) {
            // continue                                                                       <L 5090>
            goto start_for_0;
        }
        // adr = tendon_adr[i]                                                                <L 5093>
        var_12 = wp::address(var_tendon_adr, var_6);
        var_15 = wp::load(var_12, var_tendon_adr, var_14);
        var_13 = wp::copy(var_15);
        // tendonnum = tendon_num[i]                                                          <L 5094>
        var_16 = wp::address(var_tendon_num, var_6);
        var_19 = wp::load(var_16, var_tendon_num, var_18);
        var_17 = wp::copy(var_19);
        // wrapnum = int(0)                                                                   <L 5095>
        var_21 = wp::int(var_20);
        // j = int(0)                                                                         <L 5096>
        var_23 = wp::int(var_22);
        // while j < tendonnum - 1:                                                           <L 5097>
        start_while_2:;
        var_25 = wp::sub(var_17, var_24);
        var_26 = (var_23 < var_25);
        if ((var_26) == false) goto end_while_2;
            // type0 = wrap_type[adr + j + 0]                                                 <L 5099>
            var_27 = wp::add(var_13, var_23);
            var_29 = wp::add(var_27, var_28);
            var_30 = wp::address(var_wrap_type, var_29);
            var_33 = wp::load(var_30, var_wrap_type, var_32);
            var_31 = wp::copy(var_33);
            // type1 = wrap_type[adr + j + 1]                                                 <L 5100>
            var_34 = wp::add(var_13, var_23);
            var_36 = wp::add(var_34, var_35);
            var_37 = wp::address(var_wrap_type, var_36);
            var_40 = wp::load(var_37, var_wrap_type, var_39);
            var_38 = wp::copy(var_40);
            // id0 = wrap_objid[adr + j + 0]                                                  <L 5101>
            var_41 = wp::add(var_13, var_23);
            var_43 = wp::add(var_41, var_42);
            var_44 = wp::address(var_wrap_objid, var_43);
            var_47 = wp::load(var_44, var_wrap_objid, var_46);
            var_45 = wp::copy(var_47);
            // id1 = wrap_objid[adr + j + 1]                                                  <L 5102>
            var_48 = wp::add(var_13, var_23);
            var_50 = wp::add(var_48, var_49);
            var_51 = wp::address(var_wrap_objid, var_50);
            var_54 = wp::load(var_51, var_wrap_objid, var_53);
            var_52 = wp::copy(var_54);
            // pulley0 = type0 == WrapType.PULLEY                                             <L 5105>
            var_56 = (var_31 == var_55);
            // if pulley0 or type1 == WrapType.PULLEY:                                        <L 5106>
            var_57 = var_56;
            if (!var_57) {
                var_59 = (var_38 == var_58);
                var_57 = var_57 || var_59;
            }
            if (var_57) {
                // if pulley0:                                                                <L 5107>
                var_60 = wp::copy(var_56);
                if (var_60) {
                    // row = wrapcount // 2                                                   <L 5108>
                    var_62 = wp::floordiv(var_2, var_61);
                    // col = wrapcount % 2                                                    <L 5109>
                    var_64 = wp::mod(var_2, var_63);
                    // wrap_xpos_out[worldid, row][3 * col + 0] = 0.0                         <L 5110>
                    var_66 = &(wp::index(var_wrap_xpos_out, var_0, var_62));
                    var_68 = wp::mul(var_67, var_64);
                    var_70 = wp::add(var_68, var_69);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_62).component_ref(var_70)), var_65);
                    // wrap_xpos_out[worldid, row][3 * col + 1] = 0.0                         <L 5111>
                    var_72 = &(wp::index(var_wrap_xpos_out, var_0, var_62));
                    var_74 = wp::mul(var_73, var_64);
                    var_76 = wp::add(var_74, var_75);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_62).component_ref(var_76)), var_71);
                    // wrap_xpos_out[worldid, row][3 * col + 2] = 0.0                         <L 5112>
                    var_78 = &(wp::index(var_wrap_xpos_out, var_0, var_62));
                    var_80 = wp::mul(var_79, var_64);
                    var_82 = wp::add(var_80, var_81);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_62).component_ref(var_82)), var_77);
                    // wrap_obj_out[worldid, row][col] = -2                                   <L 5114>
                    var_84 = &(wp::index(var_wrap_obj_out, var_0, var_62));
                    wp::store(&(wp::index(var_wrap_obj_out, var_0, var_62).component_ref(var_64)), var_83);
                    // wrapnum += 1                                                           <L 5116>
                    var_86 = wp::add(var_21, var_85);
                    // wrapcount += 1                                                         <L 5117>
                    var_88 = wp::add(var_2, var_87);
                }
                var_89 = wp::where(var_60, var_88, var_2);
                var_90 = wp::where(var_60, var_86, var_21);
                // j += 1                                                                     <L 5120>
                var_92 = wp::add(var_23, var_91);
                // continue                                                                   <L 5121>
                wp::assign(var_2, var_89);
                wp::assign(var_21, var_90);
                wp::assign(var_23, var_92);
                goto start_while_2;
            }
            // wpnt_site0 = site_xpos_in[worldid, id0]                                        <L 5124>
            var_93 = wp::address(var_site_xpos_in, var_0, var_45);
            var_96 = wp::load(var_93, var_site_xpos_in, var_95);
            var_94 = wp::copy(var_96);
            // if type1 == WrapType.SPHERE or type1 == WrapType.CYLINDER:                     <L 5127>
            var_99 = (var_38 == var_98);
            var_97 = var_99;
            if (!var_97) {
                var_101 = (var_38 == var_100);
                var_97 = var_97 || var_101;
            }
            if (var_97) {
                // wrap_geom_xpos = wrap_geom_xpos_in[worldid, wrapgeomid]                    <L 5128>
                var_102 = wp::address(var_wrap_geom_xpos_in, var_0, var_4);
                var_105 = wp::load(var_102, var_wrap_geom_xpos_in, var_104);
                var_103 = wp::copy(var_105);
                // wpnt_geom0 = wp.spatial_top(wrap_geom_xpos)                                <L 5129>
                var_106 = wp::spatial_top(var_103);
                // wrapgeomid += 1                                                            <L 5130>
                var_108 = wp::add(var_4, var_107);
                // wrapid = id1                                                               <L 5132>
                var_109 = wp::copy(var_52);
                // id1 = wrap_objid[adr + j + 2]                                              <L 5133>
                var_110 = wp::add(var_13, var_23);
                var_112 = wp::add(var_110, var_111);
                var_113 = wp::address(var_wrap_objid, var_112);
                var_116 = wp::load(var_113, var_wrap_objid, var_115);
                var_114 = wp::copy(var_116);
                // if wp.norm_l2(wpnt_geom0) < MJ_MAXVAL:                                     <L 5134>
                var_117 = norm_l2_0(var_106);
                var_119 = (var_117 < var_118);
                if (var_119) {
                    // wpnt_geom1 = wp.spatial_bottom(wrap_geom_xpos)                         <L 5135>
                    var_120 = wp::spatial_bottom(var_103);
                    // wpnt_site1 = site_xpos_in[worldid, id1]                                <L 5136>
                    var_121 = wp::address(var_site_xpos_in, var_0, var_114);
                    var_124 = wp::load(var_121, var_site_xpos_in, var_123);
                    var_122 = wp::copy(var_124);
                    // row0 = (wrapcount + 0) // 2                                            <L 5139>
                    var_126 = wp::add(var_2, var_125);
                    var_128 = wp::floordiv(var_126, var_127);
                    // col0 = (wrapcount + 0) % 2                                             <L 5140>
                    var_130 = wp::add(var_2, var_129);
                    var_132 = wp::mod(var_130, var_131);
                    // row1 = (wrapcount + 1) // 2                                            <L 5141>
                    var_134 = wp::add(var_2, var_133);
                    var_136 = wp::floordiv(var_134, var_135);
                    // col1 = (wrapcount + 1) % 2                                             <L 5142>
                    var_138 = wp::add(var_2, var_137);
                    var_140 = wp::mod(var_138, var_139);
                    // row2 = (wrapcount + 2) // 2                                            <L 5143>
                    var_142 = wp::add(var_2, var_141);
                    var_144 = wp::floordiv(var_142, var_143);
                    // col2 = (wrapcount + 2) % 2                                             <L 5144>
                    var_146 = wp::add(var_2, var_145);
                    var_148 = wp::mod(var_146, var_147);
                    // row3 = (wrapcount + 3) // 2                                            <L 5145>
                    var_150 = wp::add(var_2, var_149);
                    var_152 = wp::floordiv(var_150, var_151);
                    // col3 = (wrapcount + 3) % 2                                             <L 5146>
                    var_154 = wp::add(var_2, var_153);
                    var_156 = wp::mod(var_154, var_155);
                    // wrap_xpos_out[worldid, row0][3 * col0 + 0] = wpnt_site0[0]             <L 5148>
                    var_158 = wp::extract(var_94, var_157);
                    var_159 = &(wp::index(var_wrap_xpos_out, var_0, var_128));
                    var_161 = wp::mul(var_160, var_132);
                    var_163 = wp::add(var_161, var_162);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_128).component_ref(var_163)), var_158);
                    // wrap_xpos_out[worldid, row0][3 * col0 + 1] = wpnt_site0[1]             <L 5149>
                    var_165 = wp::extract(var_94, var_164);
                    var_166 = &(wp::index(var_wrap_xpos_out, var_0, var_128));
                    var_168 = wp::mul(var_167, var_132);
                    var_170 = wp::add(var_168, var_169);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_128).component_ref(var_170)), var_165);
                    // wrap_xpos_out[worldid, row0][3 * col0 + 2] = wpnt_site0[2]             <L 5150>
                    var_172 = wp::extract(var_94, var_171);
                    var_173 = &(wp::index(var_wrap_xpos_out, var_0, var_128));
                    var_175 = wp::mul(var_174, var_132);
                    var_177 = wp::add(var_175, var_176);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_128).component_ref(var_177)), var_172);
                    // wrap_xpos_out[worldid, row1][3 * col1 + 0] = wpnt_geom0[0]             <L 5152>
                    var_179 = wp::extract(var_106, var_178);
                    var_180 = &(wp::index(var_wrap_xpos_out, var_0, var_136));
                    var_182 = wp::mul(var_181, var_140);
                    var_184 = wp::add(var_182, var_183);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_136).component_ref(var_184)), var_179);
                    // wrap_xpos_out[worldid, row1][3 * col1 + 1] = wpnt_geom0[1]             <L 5153>
                    var_186 = wp::extract(var_106, var_185);
                    var_187 = &(wp::index(var_wrap_xpos_out, var_0, var_136));
                    var_189 = wp::mul(var_188, var_140);
                    var_191 = wp::add(var_189, var_190);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_136).component_ref(var_191)), var_186);
                    // wrap_xpos_out[worldid, row1][3 * col1 + 2] = wpnt_geom0[2]             <L 5154>
                    var_193 = wp::extract(var_106, var_192);
                    var_194 = &(wp::index(var_wrap_xpos_out, var_0, var_136));
                    var_196 = wp::mul(var_195, var_140);
                    var_198 = wp::add(var_196, var_197);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_136).component_ref(var_198)), var_193);
                    // wrap_xpos_out[worldid, row2][3 * col2 + 0] = wpnt_geom1[0]             <L 5156>
                    var_200 = wp::extract(var_120, var_199);
                    var_201 = &(wp::index(var_wrap_xpos_out, var_0, var_144));
                    var_203 = wp::mul(var_202, var_148);
                    var_205 = wp::add(var_203, var_204);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_144).component_ref(var_205)), var_200);
                    // wrap_xpos_out[worldid, row2][3 * col2 + 1] = wpnt_geom1[1]             <L 5157>
                    var_207 = wp::extract(var_120, var_206);
                    var_208 = &(wp::index(var_wrap_xpos_out, var_0, var_144));
                    var_210 = wp::mul(var_209, var_148);
                    var_212 = wp::add(var_210, var_211);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_144).component_ref(var_212)), var_207);
                    // wrap_xpos_out[worldid, row2][3 * col2 + 2] = wpnt_geom1[2]             <L 5158>
                    var_214 = wp::extract(var_120, var_213);
                    var_215 = &(wp::index(var_wrap_xpos_out, var_0, var_144));
                    var_217 = wp::mul(var_216, var_148);
                    var_219 = wp::add(var_217, var_218);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_144).component_ref(var_219)), var_214);
                    // wrap_xpos_out[worldid, row3][3 * col3 + 0] = wpnt_site1[0]             <L 5160>
                    var_221 = wp::extract(var_122, var_220);
                    var_222 = &(wp::index(var_wrap_xpos_out, var_0, var_152));
                    var_224 = wp::mul(var_223, var_156);
                    var_226 = wp::add(var_224, var_225);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_152).component_ref(var_226)), var_221);
                    // wrap_xpos_out[worldid, row3][3 * col3 + 1] = wpnt_site1[1]             <L 5161>
                    var_228 = wp::extract(var_122, var_227);
                    var_229 = &(wp::index(var_wrap_xpos_out, var_0, var_152));
                    var_231 = wp::mul(var_230, var_156);
                    var_233 = wp::add(var_231, var_232);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_152).component_ref(var_233)), var_228);
                    // wrap_xpos_out[worldid, row3][3 * col3 + 2] = wpnt_site1[2]             <L 5162>
                    var_235 = wp::extract(var_122, var_234);
                    var_236 = &(wp::index(var_wrap_xpos_out, var_0, var_152));
                    var_238 = wp::mul(var_237, var_156);
                    var_240 = wp::add(var_238, var_239);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_152).component_ref(var_240)), var_235);
                    // wrap_obj_out[worldid, row0][col0] = -1                                 <L 5164>
                    var_242 = &(wp::index(var_wrap_obj_out, var_0, var_128));
                    wp::store(&(wp::index(var_wrap_obj_out, var_0, var_128).component_ref(var_132)), var_241);
                    // wrap_obj_out[worldid, row1][col1] = wrapid                             <L 5165>
                    var_243 = &(wp::index(var_wrap_obj_out, var_0, var_136));
                    wp::store(&(wp::index(var_wrap_obj_out, var_0, var_136).component_ref(var_140)), var_109);
                    // wrap_obj_out[worldid, row2][col2] = wrapid                             <L 5166>
                    var_244 = &(wp::index(var_wrap_obj_out, var_0, var_144));
                    wp::store(&(wp::index(var_wrap_obj_out, var_0, var_144).component_ref(var_148)), var_109);
                    // wrapnum += 3                                                           <L 5168>
                    var_246 = wp::add(var_21, var_245);
                    // wrapcount += 3                                                         <L 5169>
                    var_248 = wp::add(var_2, var_247);
                    // j += 2                                                                 <L 5170>
                    var_250 = wp::add(var_23, var_249);
                }
                else {
                    // row0 = (wrapcount + 0) // 2                                            <L 5173>
                    var_252 = wp::add(var_2, var_251);
                    var_254 = wp::floordiv(var_252, var_253);
                    // col0 = (wrapcount + 0) % 2                                             <L 5174>
                    var_256 = wp::add(var_2, var_255);
                    var_258 = wp::mod(var_256, var_257);
                    // wrap_xpos_out[worldid, row0][3 * col0 + 0] = wpnt_site0[0]             <L 5176>
                    var_260 = wp::extract(var_94, var_259);
                    var_261 = &(wp::index(var_wrap_xpos_out, var_0, var_254));
                    var_263 = wp::mul(var_262, var_258);
                    var_265 = wp::add(var_263, var_264);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_254).component_ref(var_265)), var_260);
                    // wrap_xpos_out[worldid, row0][3 * col0 + 1] = wpnt_site0[1]             <L 5177>
                    var_267 = wp::extract(var_94, var_266);
                    var_268 = &(wp::index(var_wrap_xpos_out, var_0, var_254));
                    var_270 = wp::mul(var_269, var_258);
                    var_272 = wp::add(var_270, var_271);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_254).component_ref(var_272)), var_267);
                    // wrap_xpos_out[worldid, row0][3 * col0 + 2] = wpnt_site0[2]             <L 5178>
                    var_274 = wp::extract(var_94, var_273);
                    var_275 = &(wp::index(var_wrap_xpos_out, var_0, var_254));
                    var_277 = wp::mul(var_276, var_258);
                    var_279 = wp::add(var_277, var_278);
                    wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_254).component_ref(var_279)), var_274);
                    // wrap_obj_out[worldid, row0][col0] = -1                                 <L 5180>
                    var_281 = &(wp::index(var_wrap_obj_out, var_0, var_254));
                    wp::store(&(wp::index(var_wrap_obj_out, var_0, var_254).component_ref(var_258)), var_280);
                    // wrapnum += 1                                                           <L 5182>
                    var_283 = wp::add(var_21, var_282);
                    // wrapcount += 1                                                         <L 5183>
                    var_285 = wp::add(var_2, var_284);
                    // j += 2                                                                 <L 5184>
                    var_287 = wp::add(var_23, var_286);
                }
                var_288 = wp::where(var_119, var_248, var_285);
                var_289 = wp::where(var_119, var_246, var_283);
                var_290 = wp::where(var_119, var_250, var_287);
                var_291 = wp::where(var_119, var_128, var_254);
                var_292 = wp::where(var_119, var_132, var_258);
            }
            else {
                // row0 = (wrapcount + 0) // 2                                                <L 5187>
                var_294 = wp::add(var_2, var_293);
                var_296 = wp::floordiv(var_294, var_295);
                // col0 = (wrapcount + 0) % 2                                                 <L 5188>
                var_298 = wp::add(var_2, var_297);
                var_300 = wp::mod(var_298, var_299);
                // wrap_xpos_out[worldid, row0][3 * col0 + 0] = wpnt_site0[0]                 <L 5190>
                var_302 = wp::extract(var_94, var_301);
                var_303 = &(wp::index(var_wrap_xpos_out, var_0, var_296));
                var_305 = wp::mul(var_304, var_300);
                var_307 = wp::add(var_305, var_306);
                wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_296).component_ref(var_307)), var_302);
                // wrap_xpos_out[worldid, row0][3 * col0 + 1] = wpnt_site0[1]                 <L 5191>
                var_309 = wp::extract(var_94, var_308);
                var_310 = &(wp::index(var_wrap_xpos_out, var_0, var_296));
                var_312 = wp::mul(var_311, var_300);
                var_314 = wp::add(var_312, var_313);
                wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_296).component_ref(var_314)), var_309);
                // wrap_xpos_out[worldid, row0][3 * col0 + 2] = wpnt_site0[2]                 <L 5192>
                var_316 = wp::extract(var_94, var_315);
                var_317 = &(wp::index(var_wrap_xpos_out, var_0, var_296));
                var_319 = wp::mul(var_318, var_300);
                var_321 = wp::add(var_319, var_320);
                wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_296).component_ref(var_321)), var_316);
                // wrap_obj_out[worldid, row0][col0] = -1                                     <L 5194>
                var_323 = &(wp::index(var_wrap_obj_out, var_0, var_296));
                wp::store(&(wp::index(var_wrap_obj_out, var_0, var_296).component_ref(var_300)), var_322);
                // wrapnum += 1                                                               <L 5196>
                var_325 = wp::add(var_21, var_324);
                // wrapcount += 1                                                             <L 5197>
                var_327 = wp::add(var_2, var_326);
                // j += 1                                                                     <L 5198>
                var_329 = wp::add(var_23, var_328);
            }
            var_330 = wp::where(var_97, var_288, var_327);
            var_331 = wp::where(var_97, var_108, var_4);
            var_332 = wp::where(var_97, var_289, var_325);
            var_333 = wp::where(var_97, var_290, var_329);
            var_334 = wp::where(var_97, var_114, var_52);
            var_335 = wp::where(var_97, var_291, var_296);
            var_336 = wp::where(var_97, var_292, var_300);
            // if adr + j + 1 < wrap_type.shape[0]:                                           <L 5201>
            var_337 = wp::add(var_13, var_333);
            var_339 = wp::add(var_337, var_338);
            var_340 = &(var_wrap_type.shape);
            var_343 = wp::load(var_340);
            var_342 = wp::extract(var_343, var_341);
            var_344 = (var_339 < var_342);
            if (var_344) {
                // last_before_pulley = wrap_type[adr + j + 1] == WrapType.PULLEY             <L 5202>
                var_345 = wp::add(var_13, var_333);
                var_347 = wp::add(var_345, var_346);
                var_348 = wp::address(var_wrap_type, var_347);
                var_352 = wp::load(var_348, var_wrap_type, var_351);
                var_350 = (var_352 == var_349);
            }
            else {
                // last_before_pulley = False                                                 <L 5204>
            }
            var_354 = wp::where(var_344, var_350, var_353);
            // if j == tendonnum - 1 or last_before_pulley:                                   <L 5206>
            var_357 = wp::sub(var_17, var_356);
            var_358 = (var_333 == var_357);
            var_355 = var_358;
            if (!var_355) {
                var_355 = var_355 || var_354;
            }
            if (var_355) {
                // row0 = (wrapcount + 0) // 2                                                <L 5207>
                var_360 = wp::add(var_330, var_359);
                var_362 = wp::floordiv(var_360, var_361);
                // col0 = (wrapcount + 0) % 2                                                 <L 5208>
                var_364 = wp::add(var_330, var_363);
                var_366 = wp::mod(var_364, var_365);
                // wpnt_site1 = site_xpos_in[worldid, id1]                                    <L 5210>
                var_367 = wp::address(var_site_xpos_in, var_0, var_334);
                var_370 = wp::load(var_367, var_site_xpos_in, var_369);
                var_368 = wp::copy(var_370);
                // wrap_xpos_out[worldid, row0][3 * col0 + 0] = wpnt_site1[0]                 <L 5211>
                var_372 = wp::extract(var_368, var_371);
                var_373 = &(wp::index(var_wrap_xpos_out, var_0, var_362));
                var_375 = wp::mul(var_374, var_366);
                var_377 = wp::add(var_375, var_376);
                wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_362).component_ref(var_377)), var_372);
                // wrap_xpos_out[worldid, row0][3 * col0 + 1] = wpnt_site1[1]                 <L 5212>
                var_379 = wp::extract(var_368, var_378);
                var_380 = &(wp::index(var_wrap_xpos_out, var_0, var_362));
                var_382 = wp::mul(var_381, var_366);
                var_384 = wp::add(var_382, var_383);
                wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_362).component_ref(var_384)), var_379);
                // wrap_xpos_out[worldid, row0][3 * col0 + 2] = wpnt_site1[2]                 <L 5213>
                var_386 = wp::extract(var_368, var_385);
                var_387 = &(wp::index(var_wrap_xpos_out, var_0, var_362));
                var_389 = wp::mul(var_388, var_366);
                var_391 = wp::add(var_389, var_390);
                wp::store(&(wp::index(var_wrap_xpos_out, var_0, var_362).component_ref(var_391)), var_386);
                // wrap_obj_out[worldid, row0][col0] = -1                                     <L 5215>
                var_393 = &(wp::index(var_wrap_obj_out, var_0, var_362));
                wp::store(&(wp::index(var_wrap_obj_out, var_0, var_362).component_ref(var_366)), var_392);
                // wrapnum += 1                                                               <L 5216>
                var_395 = wp::add(var_332, var_394);
                // wrapcount += 1                                                             <L 5217>
                var_397 = wp::add(var_330, var_396);
            }
            var_398 = wp::where(var_355, var_397, var_330);
            var_399 = wp::where(var_355, var_395, var_332);
            var_400 = wp::where(var_355, var_368, var_122);
            var_401 = wp::where(var_355, var_362, var_335);
            var_402 = wp::where(var_355, var_366, var_336);
            wp::assign(var_2, var_398);
            wp::assign(var_4, var_331);
            wp::assign(var_21, var_399);
            wp::assign(var_23, var_333);
    goto start_while_2;
    end_while_2:;
        // ten_wrapnum_out[worldid, i] = wrapnum                                              <L 5219>
        wp::array_store(var_ten_wrapnum_out, var_0, var_6, var_21);
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _spatial_tendon_wrap_4677f9af_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__spatial_tendon_wrap_4677f9af *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _spatial_tendon_wrap_4677f9af_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _spatial_tendon_wrap_4677f9af_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _spatial_tendon_wrap_4677f9af_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__spatial_tendon_wrap_4677f9af *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _spatial_tendon_wrap_4677f9af_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _spatial_tendon_wrap_4677f9af_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__spatial_tendon_wrap_4677f9af *_wp_args)
{
    _spatial_tendon_wrap_4677f9af_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__flex_vertices_48524539 {
    wp::int32 nflex;
    wp::array_t<wp::int32> flex_interp;
    wp::array_t<wp::vec_t<3, wp::int32>> flex_cellnum;
    wp::array_t<wp::int32> flex_nodeadr;
    wp::array_t<wp::int32> flex_vertadr;
    wp::array_t<wp::int32> flex_vertnum;
    wp::array_t<wp::int32> flex_vertbodyid;
    wp::array_t<wp::int32> flex_vertcell;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_vert;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_vert0;
    wp::array_t<bool> flex_centered;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flexnode_xpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flexvert_xpos_out;
};


template <bool wp_linear_contiguous>
static void _flex_vertices_48524539_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__flex_vertices_48524539 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nflex = _wp_args->nflex;
    wp::array_t<wp::int32> var_flex_interp = _wp_args->flex_interp;
    wp::array_t<wp::vec_t<3, wp::int32>> var_flex_cellnum = _wp_args->flex_cellnum;
    wp::array_t<wp::int32> var_flex_nodeadr = _wp_args->flex_nodeadr;
    wp::array_t<wp::int32> var_flex_vertadr = _wp_args->flex_vertadr;
    wp::array_t<wp::int32> var_flex_vertnum = _wp_args->flex_vertnum;
    wp::array_t<wp::int32> var_flex_vertbodyid = _wp_args->flex_vertbodyid;
    wp::array_t<wp::int32> var_flex_vertcell = _wp_args->flex_vertcell;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_vert = _wp_args->flex_vert;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_vert0 = _wp_args->flex_vert0;
    wp::array_t<bool> var_flex_centered = _wp_args->flex_centered;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in = _wp_args->xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexnode_xpos_in = _wp_args->flexnode_xpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_out = _wp_args->flexvert_xpos_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::range_t var_2;
    wp::int32 var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    bool var_8;
    const wp::int32 var_9 = 0;
    bool var_10;
    wp::int32* var_11;
    bool var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::int32* var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    const wp::int32 var_19 = 0;
    bool var_20;
    wp::vec_t<3, wp::float32>* var_21;
    wp::vec_t<3, wp::float32> var_22;
    const wp::int32 var_23 = 1;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::int32>* var_25;
    wp::vec_t<3, wp::int32> var_26;
    const wp::int32 var_27 = 1;
    wp::vec_t<3, wp::int32> var_28;
    const wp::int32 var_29 = 0;
    wp::int32 var_30;
    const wp::int32 var_31 = 1;
    wp::int32 var_32;
    const wp::int32 var_33 = 2;
    wp::int32 var_34;
    const wp::int32 var_35 = 0;
    wp::float32 var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 1;
    wp::float32 var_40;
    wp::float32 var_41;
    wp::float32 var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    wp::float32 var_45;
    wp::float32 var_46;
    wp::float32 var_47;
    wp::int32 var_48;
    const wp::int32 var_49 = 0;
    const wp::int32 var_50 = 1;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::float32 var_53;
    wp::int32 var_54;
    const wp::int32 var_55 = 0;
    const wp::int32 var_56 = 1;
    wp::int32 var_57;
    wp::int32 var_58;
    wp::float32 var_59;
    wp::int32 var_60;
    const wp::int32 var_61 = 0;
    const wp::int32 var_62 = 1;
    wp::int32 var_63;
    wp::int32 var_64;
    wp::int32* var_65;
    wp::int32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    bool var_69;
    const wp::int32 var_70 = 0;
    bool var_71;
    wp::int32 var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    wp::int32 var_75;
    wp::int32 var_76;
    bool var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::int32 var_80;
    wp::int32 var_81;
    wp::int32 var_82;
    wp::float32 var_83;
    wp::float32 var_84;
    const wp::float32 var_85 = -0.02;
    const wp::float32 var_86 = 1.02;
    wp::float32 var_87;
    wp::float32 var_88;
    wp::float32 var_89;
    const wp::float32 var_90 = -0.02;
    const wp::float32 var_91 = 1.02;
    wp::float32 var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    const wp::float32 var_95 = -0.02;
    const wp::float32 var_96 = 1.02;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    const wp::float32 var_100 = 0.0;
    const wp::float32 var_101 = 1.0;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::float32 var_104;
    const wp::float32 var_105 = 0.0;
    const wp::float32 var_106 = 1.0;
    wp::float32 var_107;
    wp::float32 var_108;
    wp::float32 var_109;
    const wp::float32 var_110 = 0.0;
    const wp::float32 var_111 = 1.0;
    wp::float32 var_112;
    wp::int32 var_113;
    wp::int32 var_114;
    wp::int32 var_115;
    wp::float32 var_116;
    wp::float32 var_117;
    wp::float32 var_118;
    wp::vec_t<3, wp::float32> var_119;
    const wp::int32 var_120 = 1;
    wp::int32 var_121;
    const wp::int32 var_122 = 1;
    wp::int32 var_123;
    wp::int32* var_124;
    wp::int32 var_125;
    const wp::int32 var_126 = 1;
    wp::int32 var_127;
    const wp::float32 var_128 = 0.0;
    const wp::float32 var_129 = 0.0;
    const wp::float32 var_130 = 0.0;
    wp::vec_t<3, wp::float32> var_131;
    const wp::int32 var_132 = 2;
    wp::int32 var_133;
    const wp::int32 var_134 = 3;
    wp::int32 var_135;
    wp::range_t var_136;
    wp::int32 var_137;
    wp::range_t var_138;
    wp::int32 var_139;
    wp::range_t var_140;
    wp::int32 var_141;
    const wp::int32 var_142 = 4;
    wp::int32 var_143;
    const wp::int32 var_144 = 2;
    wp::int32 var_145;
    wp::int32 var_146;
    wp::int32 var_147;
    wp::float32 var_148;
    const wp::float32 var_149 = 0.0;
    bool var_150;
    wp::int32 var_151;
    wp::int32 var_152;
    wp::int32 var_153;
    bool var_154;
    const wp::int32 var_155 = 0;
    bool var_156;
    const wp::int32 var_157 = 0;
    bool var_158;
    bool var_159;
    const wp::int32 var_160 = 0;
    bool var_161;
    bool var_162;
    const wp::int32 var_163 = 0;
    bool var_164;
    bool var_165;
    const wp::int32 var_166 = 0;
    wp::vec_t<3, wp::int32> var_167;
    const wp::int32 var_168 = 0;
    wp::vec_t<3, wp::int32> var_169;
    const wp::int32 var_170 = 0;
    wp::vec_t<3, wp::int32> var_171;
    wp::float32 var_172;
    wp::float32 var_173;
    wp::float32 var_174;
    wp::float32 var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    wp::float32 var_178;
    wp::float32 var_179;
    wp::float32 var_180;
    const wp::float32 var_181 = 1.0;
    wp::float32 var_182;
    const wp::float32 var_183 = -1.0;
    wp::vec_t<3, wp::float32> var_184;
    const wp::float32 var_185 = 1.0;
    wp::float32 var_186;
    const wp::float32 var_187 = -1.0;
    wp::vec_t<3, wp::float32> var_188;
    const wp::float32 var_189 = 1.0;
    wp::float32 var_190;
    const wp::float32 var_191 = -1.0;
    wp::vec_t<3, wp::float32> var_192;
    const wp::int32 var_193 = 0;
    wp::int32 var_194;
    const wp::int32 var_195 = 2;
    wp::int32 var_196;
    wp::int32 var_197;
    wp::range_t var_198;
    wp::int32 var_199;
    wp::range_t var_200;
    wp::int32 var_201;
    wp::range_t var_202;
    wp::int32 var_203;
    bool var_204;
    const wp::int32 var_205 = 2;
    bool var_206;
    const wp::int32 var_207 = 2;
    bool var_208;
    const wp::int32 var_209 = 2;
    bool var_210;
    wp::float32 var_211;
    wp::float32 var_212;
    wp::float32 var_213;
    wp::float32 var_214;
    wp::float32 var_215;
    wp::float32 var_216;
    wp::float32 var_217;
    wp::int32 var_218;
    wp::int32 var_219;
    wp::int32 var_220;
    wp::int32 var_221;
    wp::int32 var_222;
    wp::int32 var_223;
    wp::int32 var_224;
    wp::int32 var_225;
    wp::vec_t<3, wp::float32>* var_226;
    wp::vec_t<3, wp::float32> var_227;
    const wp::int32 var_228 = 2;
    wp::vec_t<3, wp::float32> var_229;
    wp::vec_t<3, wp::float32> var_230;
    wp::int32* var_231;
    wp::int32 var_232;
    const wp::int32 var_233 = 1;
    wp::int32 var_234;
    wp::vec_t<3, wp::float32>* var_235;
    wp::vec_t<3, wp::float32> var_236;
    const wp::int32 var_237 = 2;
    wp::vec_t<3, wp::float32> var_238;
    bool* var_239;
    const wp::int32 var_240 = 1;
    bool var_241;
    const wp::int32 var_242 = 1;
    bool var_243;
    const wp::int32 var_244 = 1;
    bool var_245;
    wp::mat_t<3, 3, wp::float32>* var_246;
    wp::mat_t<3, 3, wp::float32> var_247;
    const wp::int32 var_248 = 2;
    wp::mat_t<3, 3, wp::float32> var_249;
    wp::vec_t<3, wp::float32>* var_250;
    wp::vec_t<3, wp::float32> var_251;
    const wp::int32 var_252 = 1;
    wp::vec_t<3, wp::float32> var_253;
    wp::vec_t<3, wp::float32> var_254;
    wp::vec_t<3, wp::float32> var_255;
    const wp::int32 var_256 = 1;
    bool var_257;
    //---------
    // forward
    // def _flex_vertices(                                                                    <L 238>
    // worldid, vertid = wp.tid()                                                             <L 258>
    builtin_tid2d(var_0, var_1);
    // for f in range(nflex):                                                                 <L 260>
    var_2 = wp::range(var_nflex);
    start_for_0:;
        if (iter_cmp(var_2) == 0) goto end_for_0;
        var_3 = wp::iter_next(var_2);
        // locid = vertid - flex_vertadr[f]                                                   <L 261>
        var_4 = wp::address(var_flex_vertadr, var_3);
        var_7 = wp::load(var_4, var_flex_vertadr, var_6);
        var_5 = wp::sub(var_1, var_7);
        // if locid >= 0 and locid < flex_vertnum[f]:                                         <L 262>
        var_10 = (var_5 >= var_9);
        var_8 = var_10;
        if (var_8) {
            var_11 = wp::address(var_flex_vertnum, var_3);
            var_14 = wp::load(var_11, var_flex_vertnum, var_13);
            var_12 = (var_5 < var_14);
            var_8 = var_8 && var_12;
        }
        if (var_8) {
            // break                                                                          <L 263>
            goto end_for_0;
        }
        goto start_for_0;
    end_for_0:;
    // order = flex_interp[f]                                                                 <L 265>
    var_15 = wp::address(var_flex_interp, var_3);
    var_18 = wp::load(var_15, var_flex_interp, var_17);
    var_16 = wp::copy(var_18);
    // if order != 0:                                                                         <L 266>
    var_20 = (var_16 != var_19);
    if (var_20) {
        // coord = flex_vert0[vertid]                                                         <L 268>
        var_21 = wp::address(var_flex_vert0, var_1);
        var_24 = wp::load(var_21, var_flex_vert0, var_23);
        var_22 = wp::copy(var_24);
        // cn = flex_cellnum[f]                                                               <L 269>
        var_25 = wp::address(var_flex_cellnum, var_3);
        var_28 = wp::load(var_25, var_flex_cellnum, var_27);
        var_26 = wp::copy(var_28);
        // cx = cn[0]                                                                         <L 270>
        var_30 = wp::extract(var_26, var_29);
        // cy = cn[1]                                                                         <L 271>
        var_32 = wp::extract(var_26, var_31);
        // cz = cn[2]                                                                         <L 272>
        var_34 = wp::extract(var_26, var_33);
        // ux = coord[0] * float(cx)                                                          <L 274>
        var_36 = wp::extract(var_22, var_35);
        var_37 = wp::float(var_30);
        var_38 = wp::mul(var_36, var_37);
        // uy = coord[1] * float(cy)                                                          <L 275>
        var_40 = wp::extract(var_22, var_39);
        var_41 = wp::float(var_32);
        var_42 = wp::mul(var_40, var_41);
        // uz = coord[2] * float(cz)                                                          <L 276>
        var_44 = wp::extract(var_22, var_43);
        var_45 = wp::float(var_34);
        var_46 = wp::mul(var_44, var_45);
        // ci = wp.clamp(int(wp.floor(ux)), 0, cx - 1)                                        <L 279>
        var_47 = wp::floor(var_38);
        var_48 = wp::int(var_47);
        var_51 = wp::sub(var_30, var_50);
        var_52 = wp::clamp(var_48, var_49, var_51);
        // cj = wp.clamp(int(wp.floor(uy)), 0, cy - 1)                                        <L 280>
        var_53 = wp::floor(var_42);
        var_54 = wp::int(var_53);
        var_57 = wp::sub(var_32, var_56);
        var_58 = wp::clamp(var_54, var_55, var_57);
        // ck = wp.clamp(int(wp.floor(uz)), 0, cz - 1)                                        <L 281>
        var_59 = wp::floor(var_46);
        var_60 = wp::int(var_59);
        var_63 = wp::sub(var_34, var_62);
        var_64 = wp::clamp(var_60, var_61, var_63);
        // cell = flex_vertcell[vertid]                                                       <L 284>
        var_65 = wp::address(var_flex_vertcell, var_1);
        var_68 = wp::load(var_65, var_flex_vertcell, var_67);
        var_66 = wp::copy(var_68);
        // if cell >= 0 and cell != ci * cy * cz + cj * cz + ck:                              <L 285>
        var_71 = (var_66 >= var_70);
        var_69 = var_71;
        if (var_69) {
            var_72 = wp::mul(var_52, var_32);
            var_73 = wp::mul(var_72, var_34);
            var_74 = wp::mul(var_58, var_34);
            var_75 = wp::add(var_73, var_74);
            var_76 = wp::add(var_75, var_64);
            var_77 = (var_66 != var_76);
            var_69 = var_69 && var_77;
        }
        if (var_69) {
            // ck = cell % cz                                                                 <L 286>
            var_78 = wp::mod(var_66, var_34);
            // cj = (cell // cz) % cy                                                         <L 287>
            var_79 = wp::floordiv(var_66, var_34);
            var_80 = wp::mod(var_79, var_32);
            // ci = cell // (cy * cz)                                                         <L 288>
            var_81 = wp::mul(var_32, var_34);
            var_82 = wp::floordiv(var_66, var_81);
            // local_x = wp.clamp(ux - float(ci), -0.02, 1.02)                                <L 289>
            var_83 = wp::float(var_82);
            var_84 = wp::sub(var_38, var_83);
            var_87 = wp::clamp(var_84, var_85, var_86);
            // local_y = wp.clamp(uy - float(cj), -0.02, 1.02)                                <L 290>
            var_88 = wp::float(var_80);
            var_89 = wp::sub(var_42, var_88);
            var_92 = wp::clamp(var_89, var_90, var_91);
            // local_z = wp.clamp(uz - float(ck), -0.02, 1.02)                                <L 291>
            var_93 = wp::float(var_78);
            var_94 = wp::sub(var_46, var_93);
            var_97 = wp::clamp(var_94, var_95, var_96);
        }
        else {
            // local_x = wp.clamp(ux - float(ci), 0.0, 1.0)                                   <L 293>
            var_98 = wp::float(var_52);
            var_99 = wp::sub(var_38, var_98);
            var_102 = wp::clamp(var_99, var_100, var_101);
            // local_y = wp.clamp(uy - float(cj), 0.0, 1.0)                                   <L 294>
            var_103 = wp::float(var_58);
            var_104 = wp::sub(var_42, var_103);
            var_107 = wp::clamp(var_104, var_105, var_106);
            // local_z = wp.clamp(uz - float(ck), 0.0, 1.0)                                   <L 295>
            var_108 = wp::float(var_64);
            var_109 = wp::sub(var_46, var_108);
            var_112 = wp::clamp(var_109, var_110, var_111);
        }
        var_113 = wp::where(var_69, var_82, var_52);
        var_114 = wp::where(var_69, var_80, var_58);
        var_115 = wp::where(var_69, var_78, var_64);
        var_116 = wp::where(var_69, var_87, var_102);
        var_117 = wp::where(var_69, var_92, var_107);
        var_118 = wp::where(var_69, var_97, var_112);
        // local = wp.vec3(local_x, local_y, local_z)                                         <L 296>
        var_119 = wp::vec_t<3, wp::float32>(var_116, var_117, var_118);
        // ny_g = cy + 1                                                                      <L 299>
        var_121 = wp::add(var_32, var_120);
        // nz_g = cz + 1                                                                      <L 300>
        var_123 = wp::add(var_34, var_122);
        // nstart = flex_nodeadr[f]                                                           <L 301>
        var_124 = wp::address(var_flex_nodeadr, var_3);
        var_127 = wp::load(var_124, var_flex_nodeadr, var_126);
        var_125 = wp::copy(var_127);
        // result = wp.vec3(0.0, 0.0, 0.0)                                                    <L 304>
        var_131 = wp::vec_t<3, wp::float32>(var_128, var_129, var_130);
        // two = int(2)                                                                       <L 305>
        var_133 = wp::int(var_132);
        // three = int(3)                                                                     <L 306>
        var_135 = wp::int(var_134);
        // for li in range(two):                                                              <L 307>
        var_136 = wp::range(var_133);
        start_for_2:;
            if (iter_cmp(var_136) == 0) goto end_for_2;
            var_137 = wp::iter_next(var_136);
            // for lj in range(two):                                                          <L 308>
            var_138 = wp::range(var_133);
            start_for_4:;
                if (iter_cmp(var_138) == 0) goto end_for_4;
                var_139 = wp::iter_next(var_138);
                // for lk in range(two):                                                      <L 309>
                var_140 = wp::range(var_133);
                start_for_6:;
                    if (iter_cmp(var_140) == 0) goto end_for_6;
                    var_141 = wp::iter_next(var_140);
                    // w = support.eval_basis_trilinear(local, li * 4 + lj * 2 + lk)          <L 310>
                    var_143 = wp::mul(var_137, var_142);
                    var_145 = wp::mul(var_139, var_144);
                    var_146 = wp::add(var_143, var_145);
                    var_147 = wp::add(var_146, var_141);
                    var_148 = eval_basis_trilinear_0(var_119, var_147);
                    // if w != 0.0:                                                           <L 311>
                    var_150 = (var_148 != var_149);
                    if (var_150) {
                        // gi = ci + li                                                       <L 312>
                        var_151 = wp::add(var_113, var_137);
                        // gj = cj + lj                                                       <L 313>
                        var_152 = wp::add(var_114, var_139);
                        // gk = ck + lk                                                       <L 314>
                        var_153 = wp::add(var_115, var_141);
                        // is_int = order < 0 and gi > 0 and gi < cx and gj > 0 and gj < cy and gk > 0 and gk < cz       <L 315>
                        var_156 = (var_16 < var_155);
                        var_154 = var_156;
                        if (var_154) {
                            var_158 = (var_151 > var_157);
                            var_154 = var_154 && var_158;
                        }
                        if (var_154) {
                            var_159 = (var_151 < var_30);
                            var_154 = var_154 && var_159;
                        }
                        if (var_154) {
                            var_161 = (var_152 > var_160);
                            var_154 = var_154 && var_161;
                        }
                        if (var_154) {
                            var_162 = (var_152 < var_32);
                            var_154 = var_154 && var_162;
                        }
                        if (var_154) {
                            var_164 = (var_153 > var_163);
                            var_154 = var_154 && var_164;
                        }
                        if (var_154) {
                            var_165 = (var_153 < var_34);
                            var_154 = var_154 && var_165;
                        }
                        // idx_x = wp.vec3i(0, cx, gi)                                        <L 316>
                        var_167 = wp::vec_t<3, wp::int32>(var_166, var_30, var_151);
                        // idx_y = wp.vec3i(0, cy, gj)                                        <L 317>
                        var_169 = wp::vec_t<3, wp::int32>(var_168, var_32, var_152);
                        // idx_z = wp.vec3i(0, cz, gk)                                        <L 318>
                        var_171 = wp::vec_t<3, wp::int32>(var_170, var_34, var_153);
                        // s = float(gi) / float(cx)                                          <L 319>
                        var_172 = wp::float(var_151);
                        var_173 = wp::float(var_30);
                        var_174 = wp::div(var_172, var_173);
                        // t = float(gj) / float(cy)                                          <L 320>
                        var_175 = wp::float(var_152);
                        var_176 = wp::float(var_32);
                        var_177 = wp::div(var_175, var_176);
                        // u = float(gk) / float(cz)                                          <L 321>
                        var_178 = wp::float(var_153);
                        var_179 = wp::float(var_34);
                        var_180 = wp::div(var_178, var_179);
                        // wx = wp.vec3(1.0 - s, s, -1.0)                                     <L 322>
                        var_182 = wp::sub(var_181, var_174);
                        var_184 = wp::vec_t<3, wp::float32>(var_182, var_174, var_183);
                        // wy = wp.vec3(1.0 - t, t, -1.0)                                     <L 323>
                        var_186 = wp::sub(var_185, var_177);
                        var_188 = wp::vec_t<3, wp::float32>(var_186, var_177, var_187);
                        // wz = wp.vec3(1.0 - u, u, -1.0)                                     <L 324>
                        var_190 = wp::sub(var_189, var_180);
                        var_192 = wp::vec_t<3, wp::float32>(var_190, var_180, var_191);
                        // a_start = int(0) if is_int else int(2)                             <L 325>
                        if (var_154) {
                            var_194 = wp::int(var_193);
                        }
                        else {
                            var_196 = wp::int(var_195);
                        }
                        var_197 = wp::where(var_154, var_194, var_196);
                        // for a in range(a_start, three):                                    <L 326>
                        var_198 = wp::range(var_197, var_135);
                        start_for_8:;
                            if (iter_cmp(var_198) == 0) goto end_for_8;
                            var_199 = wp::iter_next(var_198);
                            // for b in range(a_start, three):                                <L 327>
                            var_200 = wp::range(var_197, var_135);
                            start_for_10:;
                                if (iter_cmp(var_200) == 0) goto end_for_10;
                                var_201 = wp::iter_next(var_200);
                                // for c in range(a_start, three):                            <L 328>
                                var_202 = wp::range(var_197, var_135);
                                start_for_12:;
                                    if (iter_cmp(var_202) == 0) goto end_for_12;
                                    var_203 = wp::iter_next(var_202);
                                    // if is_int and a == 2 and b == 2 and c == 2:            <L 329>
                                    var_204 = var_154;
                                    if (var_204) {
                                        var_206 = (var_199 == var_205);
                                        var_204 = var_204 && var_206;
                                    }
                                    if (var_204) {
                                        var_208 = (var_201 == var_207);
                                        var_204 = var_204 && var_208;
                                    }
                                    if (var_204) {
                                        var_210 = (var_203 == var_209);
                                        var_204 = var_204 && var_210;
                                    }
                                    if (var_204) {
                                        // continue                                           <L 330>
                                        goto start_for_12;
                                    }
                                    // w_tfi = w * wx[a] * wy[b] * wz[c] if is_int else w       <L 331>
                                    if (var_154) {
                                        var_211 = wp::extract(var_184, var_199);
                                        var_212 = wp::mul(var_148, var_211);
                                        var_213 = wp::extract(var_188, var_201);
                                        var_214 = wp::mul(var_212, var_213);
                                        var_215 = wp::extract(var_192, var_203);
                                        var_216 = wp::mul(var_214, var_215);
                                    }
                                    else {
                                    }
                                    var_217 = wp::where(var_154, var_216, var_148);
                                    // node_idx = (idx_x[a] * ny_g + idx_y[b]) * nz_g + idx_z[c]       <L 332>
                                    var_218 = wp::extract(var_167, var_199);
                                    var_219 = wp::mul(var_218, var_121);
                                    var_220 = wp::extract(var_169, var_201);
                                    var_221 = wp::add(var_219, var_220);
                                    var_222 = wp::mul(var_221, var_123);
                                    var_223 = wp::extract(var_171, var_203);
                                    var_224 = wp::add(var_222, var_223);
                                    // result += w_tfi * flexnode_xpos_in[worldid, nstart + node_idx]       <L 333>
                                    var_225 = wp::add(var_125, var_224);
                                    var_226 = wp::address(var_flexnode_xpos_in, var_0, var_225);
                                    var_229 = wp::load(var_226, var_flexnode_xpos_in, var_228);
                                    var_227 = wp::mul(var_217, var_229);
                                    var_230 = wp::add(var_131, var_227);
                                    wp::assign(var_131, var_230);
                                    goto start_for_12;
                                end_for_12:;
                                goto start_for_10;
                            end_for_10:;
                            goto start_for_8;
                        end_for_8:;
                    }
                    goto start_for_6;
                end_for_6:;
                goto start_for_4;
            end_for_4:;
            goto start_for_2;
        end_for_2:;
        // flexvert_xpos_out[worldid, vertid] = result                                        <L 335>
        wp::array_store(var_flexvert_xpos_out, var_0, var_1, var_131);
    }
    else {
        // bodyid = flex_vertbodyid[vertid]                                                   <L 338>
        var_231 = wp::address(var_flex_vertbodyid, var_1);
        var_234 = wp::load(var_231, var_flex_vertbodyid, var_233);
        var_232 = wp::copy(var_234);
        // xpos = xpos_in[worldid, bodyid]                                                    <L 339>
        var_235 = wp::address(var_xpos_in, var_0, var_232);
        var_238 = wp::load(var_235, var_xpos_in, var_237);
        var_236 = wp::copy(var_238);
        // if flex_centered[f]:                                                               <L 341>
        var_239 = wp::address(var_flex_centered, var_3);
        var_241 = wp::load(var_239, var_flex_centered, var_240);
        if (var_241) {
            // flexvert_xpos_out[worldid, vertid] = xpos                                      <L 342>
            wp::array_store(var_flexvert_xpos_out, var_0, var_1, var_236);
        }
        var_243 = wp::load(var_239, var_flex_centered, var_242);
        var_245 = wp::load(var_239, var_flex_centered, var_244);
        if (!var_245) {
            // xmat = xmat_in[worldid, bodyid]                                                <L 344>
            var_246 = wp::address(var_xmat_in, var_0, var_232);
            var_249 = wp::load(var_246, var_xmat_in, var_248);
            var_247 = wp::copy(var_249);
            // local_pos = flex_vert[vertid]                                                  <L 345>
            var_250 = wp::address(var_flex_vert, var_1);
            var_253 = wp::load(var_250, var_flex_vert, var_252);
            var_251 = wp::copy(var_253);
            // flexvert_xpos_out[worldid, vertid] = xmat @ local_pos + xpos                   <L 346>
            var_254 = wp::mul(var_247, var_251);
            var_255 = wp::add(var_254, var_236);
            wp::array_store(var_flexvert_xpos_out, var_0, var_1, var_255);
        }
        var_257 = wp::load(var_239, var_flex_centered, var_256);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _flex_vertices_48524539_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_vertices_48524539 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _flex_vertices_48524539_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _flex_vertices_48524539_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _flex_vertices_48524539_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_vertices_48524539 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _flex_vertices_48524539_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _flex_vertices_48524539_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_vertices_48524539 *_wp_args)
{
    _flex_vertices_48524539_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cfrc_4a2667b1 {
    wp::array_t<wp::vec_t<10, wp::float32>> cinert_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cacc_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_ext_in;
    bool flg_cfrc_ext;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_body_out;
};


template <bool wp_linear_contiguous>
static void _cfrc_4a2667b1_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cfrc_4a2667b1 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::vec_t<10, wp::float32>> var_cinert_in = _wp_args->cinert_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_in = _wp_args->cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cacc_in = _wp_args->cacc_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_ext_in = _wp_args->cfrc_ext_in;
    bool var_flg_cfrc_ext = _wp_args->flg_cfrc_ext;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_body_out = _wp_args->cfrc_body_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    const wp::float32 var_4 = 0.0;
    const wp::float32 var_5 = 0.0;
    const wp::float32 var_6 = 0.0;
    const wp::float32 var_7 = 0.0;
    const wp::float32 var_8 = 0.0;
    const wp::float32 var_9 = 0.0;
    wp::vec_t<6, wp::float32> var_10;
    const wp::int32 var_11 = 0;
    wp::vec_t<6, wp::float32>* var_12;
    wp::vec_t<6, wp::float32> var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<6, wp::float32> var_15;
    wp::vec_t<10, wp::float32>* var_16;
    wp::vec_t<10, wp::float32> var_17;
    const wp::int32 var_18 = 2;
    wp::vec_t<10, wp::float32> var_19;
    wp::vec_t<6, wp::float32>* var_20;
    wp::vec_t<6, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::vec_t<6, wp::float32> var_23;
    wp::vec_t<6, wp::float32> var_24;
    wp::vec_t<6, wp::float32> var_25;
    wp::vec_t<6, wp::float32> var_26;
    wp::vec_t<6, wp::float32> var_27;
    bool var_28;
    wp::vec_t<6, wp::float32>* var_29;
    wp::vec_t<6, wp::float32> var_30;
    const wp::int32 var_31 = 2;
    wp::vec_t<6, wp::float32> var_32;
    wp::vec_t<6, wp::float32> var_33;
    //---------
    // forward
    // def _cfrc(                                                                             <L 1755>
    // worldid, bodyid = wp.tid()                                                             <L 1766>
    builtin_tid2d(var_0, var_1);
    // if bodyid == 0:                                                                        <L 1767>
    var_3 = (var_1 == var_2);
    if (var_3) {
        // cfrc_body_out[worldid, 0] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)        <L 1768>
        var_10 = wp::vec_t<6, wp::float32>({var_4, var_5, var_6, var_7, var_8, var_9});
        wp::array_store(var_cfrc_body_out, var_0, var_11, var_10);
        // return                                                                             <L 1769>
        return;
    }
    // cacc = cacc_in[worldid, bodyid]                                                        <L 1770>
    var_12 = wp::address(var_cacc_in, var_0, var_1);
    var_15 = wp::load(var_12, var_cacc_in, var_14);
    var_13 = wp::copy(var_15);
    // cinert = cinert_in[worldid, bodyid]                                                    <L 1771>
    var_16 = wp::address(var_cinert_in, var_0, var_1);
    var_19 = wp::load(var_16, var_cinert_in, var_18);
    var_17 = wp::copy(var_19);
    // cvel = cvel_in[worldid, bodyid]                                                        <L 1772>
    var_20 = wp::address(var_cvel_in, var_0, var_1);
    var_23 = wp::load(var_20, var_cvel_in, var_22);
    var_21 = wp::copy(var_23);
    // frc = math.inert_vec(cinert, cacc)                                                     <L 1773>
    var_24 = inert_vec_0(var_17, var_13);
    // frc += math.motion_cross_force(cvel, math.inert_vec(cinert, cvel))                     <L 1774>
    var_25 = inert_vec_0(var_17, var_21);
    var_26 = motion_cross_force_0(var_21, var_25);
    var_27 = wp::add(var_24, var_26);
    // if flg_cfrc_ext:                                                                       <L 1775>
    var_28 = wp::copy(var_flg_cfrc_ext);
    if (var_28) {
        // frc -= cfrc_ext_in[worldid, bodyid]                                                <L 1776>
        var_29 = wp::address(var_cfrc_ext_in, var_0, var_1);
        var_32 = wp::load(var_29, var_cfrc_ext_in, var_31);
        var_30 = wp::sub(var_27, var_32);
    }
    var_33 = wp::where(var_28, var_30, var_27);
    // cfrc_body_out[worldid, bodyid] = frc                                                   <L 1778>
    wp::array_store(var_cfrc_body_out, var_0, var_1, var_33);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cfrc_4a2667b1_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_4a2667b1 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cfrc_4a2667b1_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cfrc_4a2667b1_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cfrc_4a2667b1_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_4a2667b1 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cfrc_4a2667b1_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cfrc_4a2667b1_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_4a2667b1 *_wp_args)
{
    _cfrc_4a2667b1_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__flex_edges_4aa58739 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> flex_vertadr;
    wp::array_t<wp::int32> flex_vertbodyid;
    wp::array_t<wp::vec_t<2, wp::int32>> flex_edge;
    wp::array_t<wp::int32> flexedge_J_rownnz;
    wp::array_t<wp::int32> flexedge_J_rowadr;
    wp::array_t<wp::int32> flexedge_J_colind;
    wp::array_t<wp::int32> body_isdofancestor;
    wp::array_t<wp::int32> flex_edgeflexid;
    wp::array_t<wp::float32> qvel_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flexvert_xpos_in;
    wp::array_t<wp::float32> flexedge_J_out;
    wp::array_t<wp::float32> flexedge_length_out;
    wp::array_t<wp::float32> flexedge_velocity_out;
};


template <bool wp_linear_contiguous>
static void _flex_edges_4aa58739_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__flex_edges_4aa58739 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_flex_vertadr = _wp_args->flex_vertadr;
    wp::array_t<wp::int32> var_flex_vertbodyid = _wp_args->flex_vertbodyid;
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_edge = _wp_args->flex_edge;
    wp::array_t<wp::int32> var_flexedge_J_rownnz = _wp_args->flexedge_J_rownnz;
    wp::array_t<wp::int32> var_flexedge_J_rowadr = _wp_args->flexedge_J_rowadr;
    wp::array_t<wp::int32> var_flexedge_J_colind = _wp_args->flexedge_J_colind;
    wp::array_t<wp::int32> var_body_isdofancestor = _wp_args->body_isdofancestor;
    wp::array_t<wp::int32> var_flex_edgeflexid = _wp_args->flex_edgeflexid;
    wp::array_t<wp::float32> var_qvel_in = _wp_args->qvel_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in = _wp_args->flexvert_xpos_in;
    wp::array_t<wp::float32> var_flexedge_J_out = _wp_args->flexedge_J_out;
    wp::array_t<wp::float32> var_flexedge_length_out = _wp_args->flexedge_length_out;
    wp::array_t<wp::float32> var_flexedge_velocity_out = _wp_args->flexedge_velocity_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::vec_t<2, wp::int32>* var_10;
    wp::vec_t<2, wp::int32> var_11;
    const wp::int32 var_12 = 1;
    wp::vec_t<2, wp::int32> var_13;
    const wp::int32 var_14 = 0;
    wp::int32 var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::int32 var_19;
    wp::vec_t<3, wp::float32>* var_20;
    wp::vec_t<3, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32>* var_24;
    wp::vec_t<3, wp::float32> var_25;
    const wp::int32 var_26 = 2;
    wp::vec_t<3, wp::float32> var_27;
    wp::vec_t<3, wp::float32> var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::float32 var_30;
    wp::int32* var_31;
    wp::int32 var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::int32* var_35;
    wp::int32 var_36;
    const wp::int32 var_37 = 1;
    wp::int32 var_38;
    wp::int32* var_39;
    wp::int32 var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    bool var_43;
    const wp::int32 var_44 = 0;
    bool var_45;
    const wp::int32 var_46 = 0;
    bool var_47;
    const wp::int32 var_48 = 0;
    bool var_49;
    const wp::float32 var_50 = 0.0;
    wp::int32* var_51;
    wp::int32 var_52;
    const wp::int32 var_53 = 1;
    wp::int32 var_54;
    wp::int32* var_55;
    wp::int32 var_56;
    const wp::int32 var_57 = 1;
    wp::int32 var_58;
    wp::int32* var_59;
    wp::int32 var_60;
    const wp::int32 var_61 = 1;
    wp::int32 var_62;
    wp::vec_t<3, wp::float32>* var_63;
    wp::vec_t<3, wp::float32> var_64;
    const wp::int32 var_65 = 2;
    wp::vec_t<3, wp::float32> var_66;
    bool var_67;
    wp::vec_t<3, wp::float32>* var_68;
    wp::vec_t<3, wp::float32> var_69;
    const wp::int32 var_70 = 2;
    wp::vec_t<3, wp::float32> var_71;
    wp::vec_t<3, wp::float32> var_72;
    wp::vec_t<3, wp::float32> var_73;
    wp::vec_t<3, wp::float32> var_74;
    const wp::float32 var_75 = 0.0;
    wp::float32 var_76;
    wp::range_t var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::int32* var_80;
    wp::int32 var_81;
    const wp::int32 var_82 = 1;
    wp::int32 var_83;
    wp::vec_t<6, wp::float32>* var_84;
    wp::vec_t<6, wp::float32> var_85;
    const wp::int32 var_86 = 2;
    wp::vec_t<6, wp::float32> var_87;
    wp::vec_t<3, wp::float32> var_88;
    wp::vec_t<3, wp::float32> var_89;
    const wp::float32 var_90 = 0.0;
    wp::float32 var_91;
    wp::int32* var_92;
    const wp::int32 var_93 = 0;
    bool var_94;
    const wp::int32 var_95 = 2;
    wp::int32 var_96;
    wp::vec_t<3, wp::float32> var_97;
    wp::vec_t<3, wp::float32> var_98;
    wp::float32 var_99;
    wp::float32 var_100;
    wp::float32 var_101;
    wp::int32* var_102;
    const wp::int32 var_103 = 0;
    bool var_104;
    const wp::int32 var_105 = 2;
    wp::int32 var_106;
    wp::vec_t<3, wp::float32> var_107;
    wp::vec_t<3, wp::float32> var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::int32 var_112;
    wp::float32* var_113;
    wp::float32 var_114;
    const wp::int32 var_115 = 2;
    wp::float32 var_116;
    wp::float32 var_117;
    //---------
    // forward
    // def _flex_edges(                                                                       <L 386>
    // worldid, edgeid = wp.tid()                                                             <L 407>
    builtin_tid2d(var_0, var_1);
    // f = flex_edgeflexid[edgeid]                                                            <L 408>
    var_2 = wp::address(var_flex_edgeflexid, var_1);
    var_5 = wp::load(var_2, var_flex_edgeflexid, var_4);
    var_3 = wp::copy(var_5);
    // vbase = flex_vertadr[f]                                                                <L 410>
    var_6 = wp::address(var_flex_vertadr, var_3);
    var_9 = wp::load(var_6, var_flex_vertadr, var_8);
    var_7 = wp::copy(var_9);
    // v = flex_edge[edgeid]                                                                  <L 411>
    var_10 = wp::address(var_flex_edge, var_1);
    var_13 = wp::load(var_10, var_flex_edge, var_12);
    var_11 = wp::copy(var_13);
    // vbase0 = vbase + v[0]                                                                  <L 412>
    var_15 = wp::extract(var_11, var_14);
    var_16 = wp::add(var_7, var_15);
    // vbase1 = vbase + v[1]                                                                  <L 413>
    var_18 = wp::extract(var_11, var_17);
    var_19 = wp::add(var_7, var_18);
    // pos1 = flexvert_xpos_in[worldid, vbase0]                                               <L 415>
    var_20 = wp::address(var_flexvert_xpos_in, var_0, var_16);
    var_23 = wp::load(var_20, var_flexvert_xpos_in, var_22);
    var_21 = wp::copy(var_23);
    // pos2 = flexvert_xpos_in[worldid, vbase1]                                               <L 416>
    var_24 = wp::address(var_flexvert_xpos_in, var_0, var_19);
    var_27 = wp::load(var_24, var_flexvert_xpos_in, var_26);
    var_25 = wp::copy(var_27);
    // vec = pos2 - pos1                                                                      <L 417>
    var_28 = wp::sub(var_25, var_21);
    // edge, edge_length = math.normalize_with_norm(vec)                                      <L 418>
    normalize_with_norm_0(var_28, var_29, var_30);
    // flexedge_length_out[worldid, edgeid] = edge_length                                     <L 419>
    wp::array_store(var_flexedge_length_out, var_0, var_1, var_30);
    // b1 = flex_vertbodyid[vbase0]                                                           <L 421>
    var_31 = wp::address(var_flex_vertbodyid, var_16);
    var_34 = wp::load(var_31, var_flex_vertbodyid, var_33);
    var_32 = wp::copy(var_34);
    // b2 = flex_vertbodyid[vbase1]                                                           <L 422>
    var_35 = wp::address(var_flex_vertbodyid, var_19);
    var_38 = wp::load(var_35, var_flex_vertbodyid, var_37);
    var_36 = wp::copy(var_38);
    // rownnz = flexedge_J_rownnz[edgeid]                                                     <L 424>
    var_39 = wp::address(var_flexedge_J_rownnz, var_1);
    var_42 = wp::load(var_39, var_flexedge_J_rownnz, var_41);
    var_40 = wp::copy(var_42);
    // if b1 < 0 or b2 < 0 or rownnz == 0:                                                    <L 425>
    var_45 = (var_32 < var_44);
    var_43 = var_45;
    if (!var_43) {
        var_47 = (var_36 < var_46);
        var_43 = var_43 || var_47;
    }
    if (!var_43) {
        var_49 = (var_40 == var_48);
        var_43 = var_43 || var_49;
    }
    if (var_43) {
        // flexedge_velocity_out[worldid, edgeid] = 0.0                                       <L 426>
        wp::array_store(var_flexedge_velocity_out, var_0, var_1, var_50);
        // return                                                                             <L 427>
        return;
    }
    // rowadr = flexedge_J_rowadr[edgeid]                                                     <L 429>
    var_51 = wp::address(var_flexedge_J_rowadr, var_1);
    var_54 = wp::load(var_51, var_flexedge_J_rowadr, var_53);
    var_52 = wp::copy(var_54);
    // root1 = body_rootid[b1]                                                                <L 430>
    var_55 = wp::address(var_body_rootid, var_32);
    var_58 = wp::load(var_55, var_body_rootid, var_57);
    var_56 = wp::copy(var_58);
    // root2 = body_rootid[b2]                                                                <L 431>
    var_59 = wp::address(var_body_rootid, var_36);
    var_62 = wp::load(var_59, var_body_rootid, var_61);
    var_60 = wp::copy(var_62);
    // com1 = subtree_com_in[worldid, root1]                                                  <L 432>
    var_63 = wp::address(var_subtree_com_in, var_0, var_56);
    var_66 = wp::load(var_63, var_subtree_com_in, var_65);
    var_64 = wp::copy(var_66);
    // com2 = com1 if root2 == root1 else subtree_com_in[worldid, root2]                      <L 433>
    var_67 = (var_60 == var_56);
    if (var_67) {
    }
    else {
        var_68 = wp::address(var_subtree_com_in, var_0, var_60);
        var_71 = wp::load(var_68, var_subtree_com_in, var_70);
        var_69 = wp::copy(var_71);
    }
    var_72 = wp::where(var_67, var_64, var_69);
    // offset1 = pos1 - com1                                                                  <L 434>
    var_73 = wp::sub(var_21, var_64);
    // offset2 = pos2 - com2                                                                  <L 435>
    var_74 = wp::sub(var_25, var_72);
    // vel = float(0.0)                                                                       <L 436>
    var_76 = wp::float(var_75);
    // for i in range(rownnz):                                                                <L 438>
    var_77 = wp::range(var_40);
    start_for_1:;
        if (iter_cmp(var_77) == 0) goto end_for_1;
        var_78 = wp::iter_next(var_77);
        // dofid = flexedge_J_colind[rowadr + i]                                              <L 439>
        var_79 = wp::add(var_52, var_78);
        var_80 = wp::address(var_flexedge_J_colind, var_79);
        var_83 = wp::load(var_80, var_flexedge_J_colind, var_82);
        var_81 = wp::copy(var_83);
        // cdof = cdof_in[worldid, dofid]                                                     <L 440>
        var_84 = wp::address(var_cdof_in, var_0, var_81);
        var_87 = wp::load(var_84, var_cdof_in, var_86);
        var_85 = wp::copy(var_87);
        // cdof_ang = wp.spatial_top(cdof)                                                    <L 441>
        var_88 = wp::spatial_top(var_85);
        // cdof_lin = wp.spatial_bottom(cdof)                                                 <L 442>
        var_89 = wp::spatial_bottom(var_85);
        // J_val = float(0.0)                                                                 <L 443>
        var_91 = wp::float(var_90);
        // if body_isdofancestor[b1, dofid] != 0:                                             <L 444>
        var_92 = wp::address(var_body_isdofancestor, var_32, var_81);
        var_96 = wp::load(var_92, var_body_isdofancestor, var_95);
        var_94 = (var_96 != var_93);
        if (var_94) {
            // jacp1 = cdof_lin + wp.cross(cdof_ang, offset1)                                 <L 445>
            var_97 = wp::cross(var_88, var_73);
            var_98 = wp::add(var_89, var_97);
            // J_val -= wp.dot(jacp1, edge)                                                   <L 446>
            var_99 = wp::dot(var_98, var_29);
            var_100 = wp::sub(var_91, var_99);
        }
        var_101 = wp::where(var_94, var_100, var_91);
        // if body_isdofancestor[b2, dofid] != 0:                                             <L 447>
        var_102 = wp::address(var_body_isdofancestor, var_36, var_81);
        var_106 = wp::load(var_102, var_body_isdofancestor, var_105);
        var_104 = (var_106 != var_103);
        if (var_104) {
            // jacp2 = cdof_lin + wp.cross(cdof_ang, offset2)                                 <L 448>
            var_107 = wp::cross(var_88, var_74);
            var_108 = wp::add(var_89, var_107);
            // J_val += wp.dot(jacp2, edge)                                                   <L 449>
            var_109 = wp::dot(var_108, var_29);
            var_110 = wp::add(var_101, var_109);
        }
        var_111 = wp::where(var_104, var_110, var_101);
        // flexedge_J_out[worldid, rowadr + i] = J_val                                        <L 450>
        var_112 = wp::add(var_52, var_78);
        wp::array_store(var_flexedge_J_out, var_0, var_112, var_111);
        // vel += J_val * qvel_in[worldid, dofid]                                             <L 451>
        var_113 = wp::address(var_qvel_in, var_0, var_81);
        var_116 = wp::load(var_113, var_qvel_in, var_115);
        var_114 = wp::mul(var_111, var_116);
        var_117 = wp::add(var_76, var_114);
        wp::assign(var_76, var_117);
        goto start_for_1;
    end_for_1:;
    // flexedge_velocity_out[worldid, edgeid] = vel                                           <L 453>
    wp::array_store(var_flexedge_velocity_out, var_0, var_1, var_76);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _flex_edges_4aa58739_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_edges_4aa58739 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _flex_edges_4aa58739_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _flex_edges_4aa58739_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _flex_edges_4aa58739_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_edges_4aa58739 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _flex_edges_4aa58739_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _flex_edges_4aa58739_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_edges_4aa58739 *_wp_args)
{
    _flex_edges_4aa58739_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__subtree_momentum_548e208f {
    wp::array_t<wp::float32> body_subtreemass;
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> body_mom_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_linvel_out;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_angmom_out;
};


template <bool wp_linear_contiguous>
static void _subtree_momentum_548e208f_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__subtree_momentum_548e208f *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_body_subtreemass = _wp_args->body_subtreemass;
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_body_mom_in = _wp_args->body_mom_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_linvel_out = _wp_args->subtree_linvel_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_angmom_out = _wp_args->subtree_angmom_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::vec_t<3, wp::float32>* var_4;
    wp::vec_t<3, wp::float32> var_5;
    const wp::int32 var_6 = 2;
    wp::vec_t<3, wp::float32> var_7;
    const wp::float32 var_8 = 0.0;
    wp::vec_t<3, wp::float32> var_9;
    const wp::float32 var_10 = 0.0;
    wp::vec_t<3, wp::float32> var_11;
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::range_t var_16;
    wp::int32 var_17;
    wp::vec_t<6, wp::float32>* var_18;
    wp::vec_t<6, wp::float32> var_19;
    const wp::int32 var_20 = 2;
    wp::vec_t<6, wp::float32> var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32>* var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 2;
    wp::vec_t<3, wp::float32> var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::vec_t<3, wp::float32> var_30;
    wp::vec_t<3, wp::float32> var_31;
    wp::shape_t* var_32;
    const wp::int32 var_33 = 0;
    wp::int32 var_34;
    wp::shape_t var_35;
    wp::int32 var_36;
    wp::float32* var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 2;
    wp::float32 var_40;
    const wp::float32 var_41 = 1e-15;
    wp::float32 var_42;
    wp::vec_t<3, wp::float32> var_43;
    //---------
    // forward
    // def _subtree_momentum(                                                                 <L 4551>
    // worldid, bodyid = wp.tid()                                                             <L 4569>
    builtin_tid2d(var_0, var_1);
    // if bodyid == 0:  # shifted from the tree roots in _subtree_momentum_world              <L 4570>
    var_3 = (var_1 == var_2);
    if (var_3) {
        // return                                                                             <L 4571>
        return;
    }
    // com = subtree_com_in[worldid, bodyid]                                                  <L 4572>
    var_4 = wp::address(var_subtree_com_in, var_0, var_1);
    var_7 = wp::load(var_4, var_subtree_com_in, var_6);
    var_5 = wp::copy(var_7);
    // linmom = wp.vec3(0.0)                                                                  <L 4574>
    var_9 = wp::vec_t<3, wp::float32>(var_8);
    // angmom = wp.vec3(0.0)                                                                  <L 4575>
    var_11 = wp::vec_t<3, wp::float32>(var_10);
    // for j in range(bodyid, bodyid + body_subtreenum[bodyid]):                              <L 4576>
    var_12 = wp::address(var_body_subtreenum, var_1);
    var_15 = wp::load(var_12, var_body_subtreenum, var_14);
    var_13 = wp::add(var_1, var_15);
    var_16 = wp::range(var_1, var_13);
    start_for_1:;
        if (iter_cmp(var_16) == 0) goto end_for_1;
        var_17 = wp::iter_next(var_16);
        // mom = body_mom_in[worldid, j]                                                      <L 4577>
        var_18 = wp::address(var_body_mom_in, var_0, var_17);
        var_21 = wp::load(var_18, var_body_mom_in, var_20);
        var_19 = wp::copy(var_21);
        // p = wp.spatial_bottom(mom)                                                         <L 4578>
        var_22 = wp::spatial_bottom(var_19);
        // linmom += p                                                                        <L 4579>
        var_23 = wp::add(var_9, var_22);
        // angmom += wp.spatial_top(mom) + wp.cross(xipos_in[worldid, j] - com, p)            <L 4580>
        var_24 = wp::spatial_top(var_19);
        var_25 = wp::address(var_xipos_in, var_0, var_17);
        var_28 = wp::load(var_25, var_xipos_in, var_27);
        var_26 = wp::sub(var_28, var_5);
        var_29 = wp::cross(var_26, var_22);
        var_30 = wp::add(var_24, var_29);
        var_31 = wp::add(var_11, var_30);
        wp::assign(var_9, var_23);
        wp::assign(var_11, var_31);
        goto start_for_1;
    end_for_1:;
    // subtreemass = body_subtreemass[worldid % body_subtreemass.shape[0], bodyid]            <L 4582>
    var_32 = &(var_body_subtreemass.shape);
    var_35 = wp::load(var_32);
    var_34 = wp::extract(var_35, var_33);
    var_36 = wp::mod(var_0, var_34);
    var_37 = wp::address(var_body_subtreemass, var_36, var_1);
    var_40 = wp::load(var_37, var_body_subtreemass, var_39);
    var_38 = wp::copy(var_40);
    // subtree_linvel_out[worldid, bodyid] = linmom / wp.max(MJ_MINVAL, subtreemass)          <L 4583>
    var_42 = wp::max(var_41, var_38);
    var_43 = wp::div(var_9, var_42);
    wp::array_store(var_subtree_linvel_out, var_0, var_1, var_43);
    // subtree_angmom_out[worldid, bodyid] = angmom                                           <L 4584>
    wp::array_store(var_subtree_angmom_out, var_0, var_1, var_11);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _subtree_momentum_548e208f_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_momentum_548e208f *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _subtree_momentum_548e208f_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _subtree_momentum_548e208f_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _subtree_momentum_548e208f_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_momentum_548e208f *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _subtree_momentum_548e208f_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _subtree_momentum_548e208f_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_momentum_548e208f *_wp_args)
{
    _subtree_momentum_548e208f_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__count_equality_constraints_5881a9e7 {
    wp::array_t<wp::int32> eq_type;
    wp::array_t<wp::int32> ne_in;
    wp::array_t<wp::int32> efc_type_in;
    wp::array_t<wp::int32> efc_id_in;
    wp::array_t<wp::int32> ne_connect_out;
    wp::array_t<wp::int32> ne_weld_out;
};


template <bool wp_linear_contiguous>
static void _count_equality_constraints_5881a9e7_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__count_equality_constraints_5881a9e7 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_eq_type = _wp_args->eq_type;
    wp::array_t<wp::int32> var_ne_in = _wp_args->ne_in;
    wp::array_t<wp::int32> var_efc_type_in = _wp_args->efc_type_in;
    wp::array_t<wp::int32> var_efc_id_in = _wp_args->efc_id_in;
    wp::array_t<wp::int32> var_ne_connect_out = _wp_args->ne_connect_out;
    wp::array_t<wp::int32> var_ne_weld_out = _wp_args->ne_weld_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 2;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    const wp::int32 var_14 = 0;
    bool var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    bool var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    //---------
    // forward
    // def _count_equality_constraints(                                                       <L 1883>
    // worldid, efcid = wp.tid()                                                              <L 1895>
    builtin_tid2d(var_0, var_1);
    // if efcid >= ne_in[worldid]:                                                            <L 1898>
    var_2 = wp::address(var_ne_in, var_0);
    var_5 = wp::load(var_2, var_ne_in, var_4);
    var_3 = (var_1 >= var_5);
    if (var_3) {
        // return                                                                             <L 1899>
        return;
    }
    // eq_id = efc_id_in[worldid, efcid]                                                      <L 1902>
    var_6 = wp::address(var_efc_id_in, var_0, var_1);
    var_9 = wp::load(var_6, var_efc_id_in, var_8);
    var_7 = wp::copy(var_9);
    // eq_constraint_type = eq_type[eq_id]                                                    <L 1903>
    var_10 = wp::address(var_eq_type, var_7);
    var_13 = wp::load(var_10, var_eq_type, var_12);
    var_11 = wp::copy(var_13);
    // if eq_constraint_type == EqType.CONNECT:                                               <L 1906>
    var_15 = (var_11 == var_14);
    if (var_15) {
        // wp.atomic_add(ne_connect_out, worldid, 1)  # kernel_analyzer: ignore[atomic]       <L 1907>
        var_17 = wp::atomic_add(var_ne_connect_out, var_0, var_16);
    }
    else {
        // elif eq_constraint_type == EqType.WELD:                                            <L 1908>
        var_19 = (var_11 == var_18);
        if (var_19) {
            // wp.atomic_add(ne_weld_out, worldid, 1)  # kernel_analyzer: ignore[atomic]       <L 1909>
            var_21 = wp::atomic_add(var_ne_weld_out, var_0, var_20);
        }
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _count_equality_constraints_5881a9e7_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__count_equality_constraints_5881a9e7 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _count_equality_constraints_5881a9e7_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _count_equality_constraints_5881a9e7_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _count_equality_constraints_5881a9e7_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__count_equality_constraints_5881a9e7 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _count_equality_constraints_5881a9e7_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _count_equality_constraints_5881a9e7_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__count_equality_constraints_5881a9e7 *_wp_args)
{
    _count_equality_constraints_5881a9e7_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__subtree_momentum_world_62d9fa01 {
    wp::int32 nbody;
    wp::array_t<wp::float32> body_subtreemass;
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_linvel_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_angmom_in;
    wp::array_t<wp::vec_t<6, wp::float32>> body_mom_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_linvel_out;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_angmom_out;
};


template <bool wp_linear_contiguous>
static void _subtree_momentum_world_62d9fa01_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__subtree_momentum_world_62d9fa01 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nbody = _wp_args->nbody;
    wp::array_t<wp::float32> var_body_subtreemass = _wp_args->body_subtreemass;
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_linvel_in = _wp_args->subtree_linvel_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_angmom_in = _wp_args->subtree_angmom_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_body_mom_in = _wp_args->body_mom_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_linvel_out = _wp_args->subtree_linvel_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_angmom_out = _wp_args->subtree_angmom_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::shape_t* var_1;
    const wp::int32 var_2 = 0;
    wp::int32 var_3;
    wp::shape_t var_4;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    wp::vec_t<6, wp::float32>* var_7;
    wp::vec_t<3, wp::float32> var_8;
    const wp::int32 var_9 = 2;
    wp::vec_t<6, wp::float32> var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    bool var_13;
    wp::vec_t<3, wp::float32>* var_14;
    const wp::float32 var_15 = 1e-15;
    wp::float32* var_16;
    wp::float32 var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::int32* var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    wp::int32 var_27;
    const wp::int32 var_28 = 0;
    wp::float32* var_29;
    wp::float32 var_30;
    const wp::int32 var_31 = 2;
    wp::float32 var_32;
    wp::vec_t<3, wp::float32> var_33;
    const wp::int32 var_34 = 0;
    wp::vec_t<3, wp::float32>* var_35;
    wp::vec_t<3, wp::float32> var_36;
    const wp::int32 var_37 = 2;
    wp::vec_t<3, wp::float32> var_38;
    const wp::int32 var_39 = 0;
    wp::vec_t<6, wp::float32>* var_40;
    wp::vec_t<3, wp::float32> var_41;
    const wp::int32 var_42 = 2;
    wp::vec_t<6, wp::float32> var_43;
    const wp::int32 var_44 = 1;
    wp::int32 var_45;
    bool var_46;
    wp::vec_t<3, wp::float32>* var_47;
    wp::vec_t<3, wp::float32> var_48;
    const wp::int32 var_49 = 2;
    wp::vec_t<3, wp::float32> var_50;
    wp::float32* var_51;
    wp::vec_t<3, wp::float32> var_52;
    const wp::int32 var_53 = 2;
    wp::float32 var_54;
    wp::vec_t<3, wp::float32>* var_55;
    wp::vec_t<3, wp::float32>* var_56;
    wp::vec_t<3, wp::float32> var_57;
    const wp::int32 var_58 = 2;
    wp::vec_t<3, wp::float32> var_59;
    wp::vec_t<3, wp::float32> var_60;
    wp::vec_t<3, wp::float32> var_61;
    const wp::int32 var_62 = 2;
    wp::vec_t<3, wp::float32> var_63;
    wp::vec_t<3, wp::float32> var_64;
    wp::int32* var_65;
    wp::int32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    const wp::int32 var_69 = 0;
    const wp::int32 var_70 = 0;
    //---------
    // forward
    // def _subtree_momentum_world(                                                           <L 4588>
    // worldid = wp.tid()                                                                     <L 4604>
    var_0 = builtin_tid1d();
    // subtreemass_id = worldid % body_subtreemass.shape[0]                                   <L 4605>
    var_1 = &(var_body_subtreemass.shape);
    var_4 = wp::load(var_1);
    var_3 = wp::extract(var_4, var_2);
    var_5 = wp::mod(var_0, var_3);
    // linmom = wp.spatial_bottom(body_mom_in[worldid, 0])                                    <L 4607>
    var_7 = wp::address(var_body_mom_in, var_0, var_6);
    var_10 = wp::load(var_7, var_body_mom_in, var_9);
    var_8 = wp::spatial_bottom(var_10);
    // rootid = int(1)                                                                        <L 4608>
    var_12 = wp::int(var_11);
    // while rootid < nbody:                                                                  <L 4609>
    start_while_0:;
    var_13 = (var_12 < var_nbody);
    if ((var_13) == false) goto end_while_0;
        // linmom += subtree_linvel_in[worldid, rootid] * wp.max(MJ_MINVAL, body_subtreemass[subtreemass_id, rootid])       <L 4611>
        var_14 = wp::address(var_subtree_linvel_in, var_0, var_12);
        var_16 = wp::address(var_body_subtreemass, var_5, var_12);
        var_19 = wp::load(var_16, var_body_subtreemass, var_18);
        var_17 = wp::max(var_15, var_19);
        var_22 = wp::load(var_14, var_subtree_linvel_in, var_21);
        var_20 = wp::mul(var_22, var_17);
        var_23 = wp::add(var_8, var_20);
        // rootid += body_subtreenum[rootid]                                                  <L 4612>
        var_24 = wp::address(var_body_subtreenum, var_12);
        var_27 = wp::load(var_24, var_body_subtreenum, var_26);
        var_25 = wp::add(var_12, var_27);
        wp::assign(var_8, var_23);
        wp::assign(var_12, var_25);
    goto start_while_0;
    end_while_0:;
    // linvel = linmom / wp.max(MJ_MINVAL, body_subtreemass[subtreemass_id, 0])               <L 4613>
    var_29 = wp::address(var_body_subtreemass, var_5, var_28);
    var_32 = wp::load(var_29, var_body_subtreemass, var_31);
    var_30 = wp::max(var_15, var_32);
    var_33 = wp::div(var_8, var_30);
    // com = subtree_com_in[worldid, 0]                                                       <L 4615>
    var_35 = wp::address(var_subtree_com_in, var_0, var_34);
    var_38 = wp::load(var_35, var_subtree_com_in, var_37);
    var_36 = wp::copy(var_38);
    // angmom = wp.spatial_top(body_mom_in[worldid, 0])                                       <L 4616>
    var_40 = wp::address(var_body_mom_in, var_0, var_39);
    var_43 = wp::load(var_40, var_body_mom_in, var_42);
    var_41 = wp::spatial_top(var_43);
    // rootid = int(1)                                                                        <L 4617>
    var_45 = wp::int(var_44);
    // while rootid < nbody:                                                                  <L 4618>
    start_while_2:;
    var_46 = (var_45 < var_nbody);
    if ((var_46) == false) goto end_while_2;
        // dv = (subtree_linvel_in[worldid, rootid] - linvel) * body_subtreemass[subtreemass_id, rootid]       <L 4619>
        var_47 = wp::address(var_subtree_linvel_in, var_0, var_45);
        var_50 = wp::load(var_47, var_subtree_linvel_in, var_49);
        var_48 = wp::sub(var_50, var_33);
        var_51 = wp::address(var_body_subtreemass, var_5, var_45);
        var_54 = wp::load(var_51, var_body_subtreemass, var_53);
        var_52 = wp::mul(var_48, var_54);
        // angmom += subtree_angmom_in[worldid, rootid] + wp.cross(subtree_com_in[worldid, rootid] - com, dv)       <L 4620>
        var_55 = wp::address(var_subtree_angmom_in, var_0, var_45);
        var_56 = wp::address(var_subtree_com_in, var_0, var_45);
        var_59 = wp::load(var_56, var_subtree_com_in, var_58);
        var_57 = wp::sub(var_59, var_36);
        var_60 = wp::cross(var_57, var_52);
        var_63 = wp::load(var_55, var_subtree_angmom_in, var_62);
        var_61 = wp::add(var_63, var_60);
        var_64 = wp::add(var_41, var_61);
        // rootid += body_subtreenum[rootid]                                                  <L 4621>
        var_65 = wp::address(var_body_subtreenum, var_45);
        var_68 = wp::load(var_65, var_body_subtreenum, var_67);
        var_66 = wp::add(var_45, var_68);
        wp::assign(var_45, var_66);
        wp::assign(var_41, var_64);
    goto start_while_2;
    end_while_2:;
    // subtree_linvel_out[worldid, 0] = linvel                                                <L 4623>
    wp::array_store(var_subtree_linvel_out, var_0, var_69, var_33);
    // subtree_angmom_out[worldid, 0] = angmom                                                <L 4624>
    wp::array_store(var_subtree_angmom_out, var_0, var_70, var_41);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _subtree_momentum_world_62d9fa01_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__subtree_momentum_world_62d9fa01 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _subtree_momentum_world_62d9fa01_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _subtree_momentum_world_62d9fa01_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _subtree_momentum_world_62d9fa01_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__subtree_momentum_world_62d9fa01 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _subtree_momentum_world_62d9fa01_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _subtree_momentum_world_62d9fa01_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__subtree_momentum_world_62d9fa01 *_wp_args)
{
    _subtree_momentum_world_62d9fa01_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cacc_world_6ec26fdb {
    wp::array_t<wp::vec_t<3, wp::float32>> gravity;
    wp::array_t<wp::vec_t<6, wp::float32>> cacc_out;
};


template <bool wp_linear_contiguous>
static void _cacc_world_6ec26fdb_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__cacc_world_6ec26fdb *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::vec_t<3, wp::float32>> var_gravity = _wp_args->gravity;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cacc_out = _wp_args->cacc_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::float32 var_1 = 0.0;
    wp::vec_t<3, wp::float32> var_2;
    wp::shape_t* var_3;
    const wp::int32 var_4 = 0;
    wp::int32 var_5;
    wp::shape_t var_6;
    wp::int32 var_7;
    wp::vec_t<3, wp::float32>* var_8;
    wp::vec_t<3, wp::float32> var_9;
    const wp::int32 var_10 = 1;
    wp::vec_t<3, wp::float32> var_11;
    wp::vec_t<6, wp::float32> var_12;
    const wp::int32 var_13 = 0;
    //---------
    // forward
    // def _cacc_world(                                                                       <L 1680>
    // worldid = wp.tid()                                                                     <L 1686>
    var_0 = builtin_tid1d();
    // cacc_out[worldid, 0] = wp.spatial_vector(wp.vec3(0.0), -gravity[worldid % gravity.shape[0]])       <L 1687>
    var_2 = wp::vec_t<3, wp::float32>(var_1);
    var_3 = &(var_gravity.shape);
    var_6 = wp::load(var_3);
    var_5 = wp::extract(var_6, var_4);
    var_7 = wp::mod(var_0, var_5);
    var_8 = wp::address(var_gravity, var_7);
    var_11 = wp::load(var_8, var_gravity, var_10);
    var_9 = wp::neg(var_11);
    var_12 = wp::vec_t<6, wp::float32>(var_2, var_9);
    wp::array_store(var_cacc_out, var_0, var_13, var_12);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cacc_world_6ec26fdb_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__cacc_world_6ec26fdb *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cacc_world_6ec26fdb_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cacc_world_6ec26fdb_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cacc_world_6ec26fdb_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__cacc_world_6ec26fdb *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cacc_world_6ec26fdb_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cacc_world_6ec26fdb_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__cacc_world_6ec26fdb *_wp_args)
{
    _cacc_world_6ec26fdb_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__flex_face_kinematics_70ee0859 {
    wp::array_t<wp::int32> flex_interp;
    wp::array_t<wp::vec_t<3, wp::int32>> flex_cellnum;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_node0;
    wp::array_t<wp::vec_t<2, wp::int32>> flex_face_map;
    wp::array_t<wp::int32> flex_face;
    wp::array_t<wp::vec_t<3, wp::float32>> flexnode_xpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> face_xpos_out;
    wp::array_t<wp::quat_t<wp::float32>> face_quat_out;
};


template <bool wp_linear_contiguous>
static void _flex_face_kinematics_70ee0859_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__flex_face_kinematics_70ee0859 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_flex_interp = _wp_args->flex_interp;
    wp::array_t<wp::vec_t<3, wp::int32>> var_flex_cellnum = _wp_args->flex_cellnum;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_node0 = _wp_args->flex_node0;
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_face_map = _wp_args->flex_face_map;
    wp::array_t<wp::int32> var_flex_face = _wp_args->flex_face;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexnode_xpos_in = _wp_args->flexnode_xpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_face_xpos_out = _wp_args->face_xpos_out;
    wp::array_t<wp::quat_t<wp::float32>> var_face_quat_out = _wp_args->face_quat_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::vec_t<2, wp::int32>* var_2;
    wp::vec_t<2, wp::int32> var_3;
    const wp::int32 var_4 = 1;
    wp::vec_t<2, wp::int32> var_5;
    const wp::int32 var_6 = 0;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::int32 var_14;
    wp::vec_t<3, wp::int32>* var_15;
    wp::vec_t<3, wp::int32> var_16;
    const wp::int32 var_17 = 1;
    wp::vec_t<3, wp::int32> var_18;
    const wp::int32 var_19 = 0;
    wp::int32 var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    const wp::int32 var_23 = 2;
    wp::int32 var_24;
    const wp::float32 var_25 = 0.0;
    wp::vec_t<3, wp::float32> var_26;
    const wp::float32 var_27 = 0.0;
    wp::vec_t<3, wp::float32> var_28;
    const wp::int32 var_29 = -1;
    wp::int32 var_30;
    const wp::int32 var_31 = -1;
    wp::int32 var_32;
    const wp::int32 var_33 = 0;
    wp::int32* var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 2;
    wp::int32 var_37;
    const wp::int32 var_38 = -1;
    bool var_39;
    const wp::int32 var_40 = 0;
    bool var_41;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::int32 var_44;
    wp::vec_t<3, wp::float32>* var_45;
    wp::vec_t<3, wp::float32> var_46;
    const wp::int32 var_47 = 2;
    wp::vec_t<3, wp::float32> var_48;
    const wp::int32 var_49 = 1;
    wp::int32 var_50;
    wp::int32 var_51;
    const wp::int32 var_52 = 1;
    wp::int32 var_53;
    wp::int32 var_54;
    const wp::int32 var_55 = 2;
    bool var_56;
    const wp::int32 var_57 = 1;
    wp::int32 var_58;
    wp::float32 var_59;
    const wp::float32 var_60 = -1.0;
    const wp::float32 var_61 = 2.0;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    const wp::int32 var_66 = 2;
    bool var_67;
    const wp::int32 var_68 = 1;
    wp::int32 var_69;
    wp::float32 var_70;
    const wp::float32 var_71 = -1.0;
    const wp::float32 var_72 = 2.0;
    wp::float32 var_73;
    wp::float32 var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    const wp::int32 var_77 = 2;
    bool var_78;
    const wp::int32 var_79 = 1;
    bool var_80;
    const wp::float32 var_81 = 1.0;
    const wp::float32 var_82 = 0.0;
    wp::float32 var_83;
    const wp::float32 var_84 = 0.5;
    wp::float32 var_85;
    const wp::int32 var_86 = 2;
    bool var_87;
    const wp::int32 var_88 = 1;
    bool var_89;
    const wp::float32 var_90 = 1.0;
    const wp::float32 var_91 = 0.0;
    wp::float32 var_92;
    const wp::float32 var_93 = 0.5;
    wp::float32 var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::vec_t<3, wp::float32> var_97;
    wp::vec_t<3, wp::float32> var_98;
    wp::vec_t<3, wp::float32> var_99;
    wp::vec_t<3, wp::float32> var_100;
    const wp::float32 var_101 = 0.0;
    wp::vec_t<3, wp::float32> var_102;
    wp::vec_t<3, wp::float32> var_103;
    wp::vec_t<3, wp::float32> var_104;
    wp::int32 var_105;
    wp::int32 var_106;
    const wp::int32 var_107 = 1;
    wp::int32* var_108;
    wp::int32 var_109;
    const wp::int32 var_110 = 2;
    wp::int32 var_111;
    const wp::int32 var_112 = -1;
    bool var_113;
    const wp::int32 var_114 = 0;
    bool var_115;
    wp::int32 var_116;
    wp::int32 var_117;
    wp::int32 var_118;
    wp::vec_t<3, wp::float32>* var_119;
    wp::vec_t<3, wp::float32> var_120;
    const wp::int32 var_121 = 2;
    wp::vec_t<3, wp::float32> var_122;
    const wp::int32 var_123 = 1;
    wp::int32 var_124;
    wp::int32 var_125;
    const wp::int32 var_126 = 1;
    wp::int32 var_127;
    wp::int32 var_128;
    const wp::int32 var_129 = 2;
    bool var_130;
    const wp::int32 var_131 = 1;
    wp::int32 var_132;
    wp::float32 var_133;
    const wp::float32 var_134 = -1.0;
    const wp::float32 var_135 = 2.0;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::float32 var_138;
    wp::float32 var_139;
    const wp::int32 var_140 = 2;
    bool var_141;
    const wp::int32 var_142 = 1;
    wp::int32 var_143;
    wp::float32 var_144;
    const wp::float32 var_145 = -1.0;
    const wp::float32 var_146 = 2.0;
    wp::float32 var_147;
    wp::float32 var_148;
    wp::float32 var_149;
    wp::float32 var_150;
    const wp::int32 var_151 = 2;
    bool var_152;
    const wp::int32 var_153 = 1;
    bool var_154;
    const wp::float32 var_155 = 1.0;
    const wp::float32 var_156 = 0.0;
    wp::float32 var_157;
    const wp::float32 var_158 = 0.5;
    wp::float32 var_159;
    const wp::int32 var_160 = 2;
    bool var_161;
    const wp::int32 var_162 = 1;
    bool var_163;
    const wp::float32 var_164 = 1.0;
    const wp::float32 var_165 = 0.0;
    wp::float32 var_166;
    const wp::float32 var_167 = 0.5;
    wp::float32 var_168;
    wp::float32 var_169;
    wp::float32 var_170;
    wp::vec_t<3, wp::float32> var_171;
    wp::vec_t<3, wp::float32> var_172;
    wp::vec_t<3, wp::float32> var_173;
    wp::vec_t<3, wp::float32> var_174;
    const wp::float32 var_175 = 0.0;
    wp::vec_t<3, wp::float32> var_176;
    wp::vec_t<3, wp::float32> var_177;
    wp::vec_t<3, wp::float32> var_178;
    wp::int32 var_179;
    wp::int32 var_180;
    wp::vec_t<3, wp::float32> var_181;
    wp::int32 var_182;
    wp::int32 var_183;
    wp::float32 var_184;
    wp::float32 var_185;
    wp::float32 var_186;
    wp::float32 var_187;
    wp::float32 var_188;
    wp::float32 var_189;
    const wp::int32 var_190 = 2;
    wp::int32* var_191;
    wp::int32 var_192;
    const wp::int32 var_193 = 2;
    wp::int32 var_194;
    const wp::int32 var_195 = -1;
    bool var_196;
    const wp::int32 var_197 = 0;
    bool var_198;
    wp::int32 var_199;
    wp::int32 var_200;
    wp::int32 var_201;
    wp::vec_t<3, wp::float32>* var_202;
    wp::vec_t<3, wp::float32> var_203;
    const wp::int32 var_204 = 2;
    wp::vec_t<3, wp::float32> var_205;
    const wp::int32 var_206 = 1;
    wp::int32 var_207;
    wp::int32 var_208;
    const wp::int32 var_209 = 1;
    wp::int32 var_210;
    wp::int32 var_211;
    const wp::int32 var_212 = 2;
    bool var_213;
    const wp::int32 var_214 = 1;
    wp::int32 var_215;
    wp::float32 var_216;
    const wp::float32 var_217 = -1.0;
    const wp::float32 var_218 = 2.0;
    wp::float32 var_219;
    wp::float32 var_220;
    wp::float32 var_221;
    wp::float32 var_222;
    const wp::int32 var_223 = 2;
    bool var_224;
    const wp::int32 var_225 = 1;
    wp::int32 var_226;
    wp::float32 var_227;
    const wp::float32 var_228 = -1.0;
    const wp::float32 var_229 = 2.0;
    wp::float32 var_230;
    wp::float32 var_231;
    wp::float32 var_232;
    wp::float32 var_233;
    const wp::int32 var_234 = 2;
    bool var_235;
    const wp::int32 var_236 = 1;
    bool var_237;
    const wp::float32 var_238 = 1.0;
    const wp::float32 var_239 = 0.0;
    wp::float32 var_240;
    const wp::float32 var_241 = 0.5;
    wp::float32 var_242;
    const wp::int32 var_243 = 2;
    bool var_244;
    const wp::int32 var_245 = 1;
    bool var_246;
    const wp::float32 var_247 = 1.0;
    const wp::float32 var_248 = 0.0;
    wp::float32 var_249;
    const wp::float32 var_250 = 0.5;
    wp::float32 var_251;
    wp::float32 var_252;
    wp::float32 var_253;
    wp::vec_t<3, wp::float32> var_254;
    wp::vec_t<3, wp::float32> var_255;
    wp::vec_t<3, wp::float32> var_256;
    wp::vec_t<3, wp::float32> var_257;
    const wp::float32 var_258 = 0.0;
    wp::vec_t<3, wp::float32> var_259;
    wp::vec_t<3, wp::float32> var_260;
    wp::vec_t<3, wp::float32> var_261;
    wp::int32 var_262;
    wp::int32 var_263;
    wp::vec_t<3, wp::float32> var_264;
    wp::int32 var_265;
    wp::int32 var_266;
    wp::float32 var_267;
    wp::float32 var_268;
    wp::float32 var_269;
    wp::float32 var_270;
    wp::float32 var_271;
    wp::float32 var_272;
    const wp::int32 var_273 = 3;
    wp::int32* var_274;
    wp::int32 var_275;
    const wp::int32 var_276 = 2;
    wp::int32 var_277;
    const wp::int32 var_278 = -1;
    bool var_279;
    const wp::int32 var_280 = 0;
    bool var_281;
    wp::int32 var_282;
    wp::int32 var_283;
    wp::int32 var_284;
    wp::vec_t<3, wp::float32>* var_285;
    wp::vec_t<3, wp::float32> var_286;
    const wp::int32 var_287 = 2;
    wp::vec_t<3, wp::float32> var_288;
    const wp::int32 var_289 = 1;
    wp::int32 var_290;
    wp::int32 var_291;
    const wp::int32 var_292 = 1;
    wp::int32 var_293;
    wp::int32 var_294;
    const wp::int32 var_295 = 2;
    bool var_296;
    const wp::int32 var_297 = 1;
    wp::int32 var_298;
    wp::float32 var_299;
    const wp::float32 var_300 = -1.0;
    const wp::float32 var_301 = 2.0;
    wp::float32 var_302;
    wp::float32 var_303;
    wp::float32 var_304;
    wp::float32 var_305;
    const wp::int32 var_306 = 2;
    bool var_307;
    const wp::int32 var_308 = 1;
    wp::int32 var_309;
    wp::float32 var_310;
    const wp::float32 var_311 = -1.0;
    const wp::float32 var_312 = 2.0;
    wp::float32 var_313;
    wp::float32 var_314;
    wp::float32 var_315;
    wp::float32 var_316;
    const wp::int32 var_317 = 2;
    bool var_318;
    const wp::int32 var_319 = 1;
    bool var_320;
    const wp::float32 var_321 = 1.0;
    const wp::float32 var_322 = 0.0;
    wp::float32 var_323;
    const wp::float32 var_324 = 0.5;
    wp::float32 var_325;
    const wp::int32 var_326 = 2;
    bool var_327;
    const wp::int32 var_328 = 1;
    bool var_329;
    const wp::float32 var_330 = 1.0;
    const wp::float32 var_331 = 0.0;
    wp::float32 var_332;
    const wp::float32 var_333 = 0.5;
    wp::float32 var_334;
    wp::float32 var_335;
    wp::float32 var_336;
    wp::vec_t<3, wp::float32> var_337;
    wp::vec_t<3, wp::float32> var_338;
    wp::vec_t<3, wp::float32> var_339;
    wp::vec_t<3, wp::float32> var_340;
    const wp::float32 var_341 = 0.0;
    wp::vec_t<3, wp::float32> var_342;
    wp::vec_t<3, wp::float32> var_343;
    wp::vec_t<3, wp::float32> var_344;
    wp::int32 var_345;
    wp::int32 var_346;
    wp::vec_t<3, wp::float32> var_347;
    wp::int32 var_348;
    wp::int32 var_349;
    wp::float32 var_350;
    wp::float32 var_351;
    wp::float32 var_352;
    wp::float32 var_353;
    wp::float32 var_354;
    wp::float32 var_355;
    const wp::int32 var_356 = 4;
    wp::int32* var_357;
    wp::int32 var_358;
    const wp::int32 var_359 = 2;
    wp::int32 var_360;
    const wp::int32 var_361 = -1;
    bool var_362;
    const wp::int32 var_363 = 0;
    bool var_364;
    wp::int32 var_365;
    wp::int32 var_366;
    wp::int32 var_367;
    wp::vec_t<3, wp::float32>* var_368;
    wp::vec_t<3, wp::float32> var_369;
    const wp::int32 var_370 = 2;
    wp::vec_t<3, wp::float32> var_371;
    const wp::int32 var_372 = 1;
    wp::int32 var_373;
    wp::int32 var_374;
    const wp::int32 var_375 = 1;
    wp::int32 var_376;
    wp::int32 var_377;
    const wp::int32 var_378 = 2;
    bool var_379;
    const wp::int32 var_380 = 1;
    wp::int32 var_381;
    wp::float32 var_382;
    const wp::float32 var_383 = -1.0;
    const wp::float32 var_384 = 2.0;
    wp::float32 var_385;
    wp::float32 var_386;
    wp::float32 var_387;
    wp::float32 var_388;
    const wp::int32 var_389 = 2;
    bool var_390;
    const wp::int32 var_391 = 1;
    wp::int32 var_392;
    wp::float32 var_393;
    const wp::float32 var_394 = -1.0;
    const wp::float32 var_395 = 2.0;
    wp::float32 var_396;
    wp::float32 var_397;
    wp::float32 var_398;
    wp::float32 var_399;
    const wp::int32 var_400 = 2;
    bool var_401;
    const wp::int32 var_402 = 1;
    bool var_403;
    const wp::float32 var_404 = 1.0;
    const wp::float32 var_405 = 0.0;
    wp::float32 var_406;
    const wp::float32 var_407 = 0.5;
    wp::float32 var_408;
    const wp::int32 var_409 = 2;
    bool var_410;
    const wp::int32 var_411 = 1;
    bool var_412;
    const wp::float32 var_413 = 1.0;
    const wp::float32 var_414 = 0.0;
    wp::float32 var_415;
    const wp::float32 var_416 = 0.5;
    wp::float32 var_417;
    wp::float32 var_418;
    wp::float32 var_419;
    wp::vec_t<3, wp::float32> var_420;
    wp::vec_t<3, wp::float32> var_421;
    wp::vec_t<3, wp::float32> var_422;
    wp::vec_t<3, wp::float32> var_423;
    const wp::float32 var_424 = 0.0;
    wp::vec_t<3, wp::float32> var_425;
    wp::vec_t<3, wp::float32> var_426;
    wp::vec_t<3, wp::float32> var_427;
    wp::int32 var_428;
    wp::int32 var_429;
    wp::vec_t<3, wp::float32> var_430;
    wp::int32 var_431;
    wp::int32 var_432;
    wp::float32 var_433;
    wp::float32 var_434;
    wp::float32 var_435;
    wp::float32 var_436;
    wp::float32 var_437;
    wp::float32 var_438;
    const wp::int32 var_439 = 5;
    wp::int32* var_440;
    wp::int32 var_441;
    const wp::int32 var_442 = 2;
    wp::int32 var_443;
    const wp::int32 var_444 = -1;
    bool var_445;
    const wp::int32 var_446 = 0;
    bool var_447;
    wp::int32 var_448;
    wp::int32 var_449;
    wp::int32 var_450;
    wp::vec_t<3, wp::float32>* var_451;
    wp::vec_t<3, wp::float32> var_452;
    const wp::int32 var_453 = 2;
    wp::vec_t<3, wp::float32> var_454;
    const wp::int32 var_455 = 1;
    wp::int32 var_456;
    wp::int32 var_457;
    const wp::int32 var_458 = 1;
    wp::int32 var_459;
    wp::int32 var_460;
    const wp::int32 var_461 = 2;
    bool var_462;
    const wp::int32 var_463 = 1;
    wp::int32 var_464;
    wp::float32 var_465;
    const wp::float32 var_466 = -1.0;
    const wp::float32 var_467 = 2.0;
    wp::float32 var_468;
    wp::float32 var_469;
    wp::float32 var_470;
    wp::float32 var_471;
    const wp::int32 var_472 = 2;
    bool var_473;
    const wp::int32 var_474 = 1;
    wp::int32 var_475;
    wp::float32 var_476;
    const wp::float32 var_477 = -1.0;
    const wp::float32 var_478 = 2.0;
    wp::float32 var_479;
    wp::float32 var_480;
    wp::float32 var_481;
    wp::float32 var_482;
    const wp::int32 var_483 = 2;
    bool var_484;
    const wp::int32 var_485 = 1;
    bool var_486;
    const wp::float32 var_487 = 1.0;
    const wp::float32 var_488 = 0.0;
    wp::float32 var_489;
    const wp::float32 var_490 = 0.5;
    wp::float32 var_491;
    const wp::int32 var_492 = 2;
    bool var_493;
    const wp::int32 var_494 = 1;
    bool var_495;
    const wp::float32 var_496 = 1.0;
    const wp::float32 var_497 = 0.0;
    wp::float32 var_498;
    const wp::float32 var_499 = 0.5;
    wp::float32 var_500;
    wp::float32 var_501;
    wp::float32 var_502;
    wp::vec_t<3, wp::float32> var_503;
    wp::vec_t<3, wp::float32> var_504;
    wp::vec_t<3, wp::float32> var_505;
    wp::vec_t<3, wp::float32> var_506;
    const wp::float32 var_507 = 0.0;
    wp::vec_t<3, wp::float32> var_508;
    wp::vec_t<3, wp::float32> var_509;
    wp::vec_t<3, wp::float32> var_510;
    wp::int32 var_511;
    wp::int32 var_512;
    wp::vec_t<3, wp::float32> var_513;
    wp::int32 var_514;
    wp::int32 var_515;
    wp::float32 var_516;
    wp::float32 var_517;
    wp::float32 var_518;
    wp::float32 var_519;
    wp::float32 var_520;
    wp::float32 var_521;
    const wp::int32 var_522 = 6;
    wp::int32* var_523;
    wp::int32 var_524;
    const wp::int32 var_525 = 2;
    wp::int32 var_526;
    const wp::int32 var_527 = -1;
    bool var_528;
    const wp::int32 var_529 = 0;
    bool var_530;
    wp::int32 var_531;
    wp::int32 var_532;
    wp::int32 var_533;
    wp::vec_t<3, wp::float32>* var_534;
    wp::vec_t<3, wp::float32> var_535;
    const wp::int32 var_536 = 2;
    wp::vec_t<3, wp::float32> var_537;
    const wp::int32 var_538 = 1;
    wp::int32 var_539;
    wp::int32 var_540;
    const wp::int32 var_541 = 1;
    wp::int32 var_542;
    wp::int32 var_543;
    const wp::int32 var_544 = 2;
    bool var_545;
    const wp::int32 var_546 = 1;
    wp::int32 var_547;
    wp::float32 var_548;
    const wp::float32 var_549 = -1.0;
    const wp::float32 var_550 = 2.0;
    wp::float32 var_551;
    wp::float32 var_552;
    wp::float32 var_553;
    wp::float32 var_554;
    const wp::int32 var_555 = 2;
    bool var_556;
    const wp::int32 var_557 = 1;
    wp::int32 var_558;
    wp::float32 var_559;
    const wp::float32 var_560 = -1.0;
    const wp::float32 var_561 = 2.0;
    wp::float32 var_562;
    wp::float32 var_563;
    wp::float32 var_564;
    wp::float32 var_565;
    const wp::int32 var_566 = 2;
    bool var_567;
    const wp::int32 var_568 = 1;
    bool var_569;
    const wp::float32 var_570 = 1.0;
    const wp::float32 var_571 = 0.0;
    wp::float32 var_572;
    const wp::float32 var_573 = 0.5;
    wp::float32 var_574;
    const wp::int32 var_575 = 2;
    bool var_576;
    const wp::int32 var_577 = 1;
    bool var_578;
    const wp::float32 var_579 = 1.0;
    const wp::float32 var_580 = 0.0;
    wp::float32 var_581;
    const wp::float32 var_582 = 0.5;
    wp::float32 var_583;
    wp::float32 var_584;
    wp::float32 var_585;
    wp::vec_t<3, wp::float32> var_586;
    wp::vec_t<3, wp::float32> var_587;
    wp::vec_t<3, wp::float32> var_588;
    wp::vec_t<3, wp::float32> var_589;
    const wp::float32 var_590 = 0.0;
    wp::vec_t<3, wp::float32> var_591;
    wp::vec_t<3, wp::float32> var_592;
    wp::vec_t<3, wp::float32> var_593;
    wp::int32 var_594;
    wp::int32 var_595;
    wp::vec_t<3, wp::float32> var_596;
    wp::int32 var_597;
    wp::int32 var_598;
    wp::float32 var_599;
    wp::float32 var_600;
    wp::float32 var_601;
    wp::float32 var_602;
    wp::float32 var_603;
    wp::float32 var_604;
    const wp::int32 var_605 = 7;
    wp::int32* var_606;
    wp::int32 var_607;
    const wp::int32 var_608 = 2;
    wp::int32 var_609;
    const wp::int32 var_610 = -1;
    bool var_611;
    const wp::int32 var_612 = 0;
    bool var_613;
    wp::int32 var_614;
    wp::int32 var_615;
    wp::int32 var_616;
    wp::vec_t<3, wp::float32>* var_617;
    wp::vec_t<3, wp::float32> var_618;
    const wp::int32 var_619 = 2;
    wp::vec_t<3, wp::float32> var_620;
    const wp::int32 var_621 = 1;
    wp::int32 var_622;
    wp::int32 var_623;
    const wp::int32 var_624 = 1;
    wp::int32 var_625;
    wp::int32 var_626;
    const wp::int32 var_627 = 2;
    bool var_628;
    const wp::int32 var_629 = 1;
    wp::int32 var_630;
    wp::float32 var_631;
    const wp::float32 var_632 = -1.0;
    const wp::float32 var_633 = 2.0;
    wp::float32 var_634;
    wp::float32 var_635;
    wp::float32 var_636;
    wp::float32 var_637;
    const wp::int32 var_638 = 2;
    bool var_639;
    const wp::int32 var_640 = 1;
    wp::int32 var_641;
    wp::float32 var_642;
    const wp::float32 var_643 = -1.0;
    const wp::float32 var_644 = 2.0;
    wp::float32 var_645;
    wp::float32 var_646;
    wp::float32 var_647;
    wp::float32 var_648;
    const wp::int32 var_649 = 2;
    bool var_650;
    const wp::int32 var_651 = 1;
    bool var_652;
    const wp::float32 var_653 = 1.0;
    const wp::float32 var_654 = 0.0;
    wp::float32 var_655;
    const wp::float32 var_656 = 0.5;
    wp::float32 var_657;
    const wp::int32 var_658 = 2;
    bool var_659;
    const wp::int32 var_660 = 1;
    bool var_661;
    const wp::float32 var_662 = 1.0;
    const wp::float32 var_663 = 0.0;
    wp::float32 var_664;
    const wp::float32 var_665 = 0.5;
    wp::float32 var_666;
    wp::float32 var_667;
    wp::float32 var_668;
    wp::vec_t<3, wp::float32> var_669;
    wp::vec_t<3, wp::float32> var_670;
    wp::vec_t<3, wp::float32> var_671;
    wp::vec_t<3, wp::float32> var_672;
    const wp::float32 var_673 = 0.0;
    wp::vec_t<3, wp::float32> var_674;
    wp::vec_t<3, wp::float32> var_675;
    wp::vec_t<3, wp::float32> var_676;
    wp::int32 var_677;
    wp::int32 var_678;
    wp::vec_t<3, wp::float32> var_679;
    wp::int32 var_680;
    wp::int32 var_681;
    wp::float32 var_682;
    wp::float32 var_683;
    wp::float32 var_684;
    wp::float32 var_685;
    wp::float32 var_686;
    wp::float32 var_687;
    const wp::int32 var_688 = 8;
    wp::int32* var_689;
    wp::int32 var_690;
    const wp::int32 var_691 = 2;
    wp::int32 var_692;
    const wp::int32 var_693 = -1;
    bool var_694;
    const wp::int32 var_695 = 0;
    bool var_696;
    wp::int32 var_697;
    wp::int32 var_698;
    wp::int32 var_699;
    wp::vec_t<3, wp::float32>* var_700;
    wp::vec_t<3, wp::float32> var_701;
    const wp::int32 var_702 = 2;
    wp::vec_t<3, wp::float32> var_703;
    const wp::int32 var_704 = 1;
    wp::int32 var_705;
    wp::int32 var_706;
    const wp::int32 var_707 = 1;
    wp::int32 var_708;
    wp::int32 var_709;
    const wp::int32 var_710 = 2;
    bool var_711;
    const wp::int32 var_712 = 1;
    wp::int32 var_713;
    wp::float32 var_714;
    const wp::float32 var_715 = -1.0;
    const wp::float32 var_716 = 2.0;
    wp::float32 var_717;
    wp::float32 var_718;
    wp::float32 var_719;
    wp::float32 var_720;
    const wp::int32 var_721 = 2;
    bool var_722;
    const wp::int32 var_723 = 1;
    wp::int32 var_724;
    wp::float32 var_725;
    const wp::float32 var_726 = -1.0;
    const wp::float32 var_727 = 2.0;
    wp::float32 var_728;
    wp::float32 var_729;
    wp::float32 var_730;
    wp::float32 var_731;
    const wp::int32 var_732 = 2;
    bool var_733;
    const wp::int32 var_734 = 1;
    bool var_735;
    const wp::float32 var_736 = 1.0;
    const wp::float32 var_737 = 0.0;
    wp::float32 var_738;
    const wp::float32 var_739 = 0.5;
    wp::float32 var_740;
    const wp::int32 var_741 = 2;
    bool var_742;
    const wp::int32 var_743 = 1;
    bool var_744;
    const wp::float32 var_745 = 1.0;
    const wp::float32 var_746 = 0.0;
    wp::float32 var_747;
    const wp::float32 var_748 = 0.5;
    wp::float32 var_749;
    wp::float32 var_750;
    wp::float32 var_751;
    wp::vec_t<3, wp::float32> var_752;
    wp::vec_t<3, wp::float32> var_753;
    wp::vec_t<3, wp::float32> var_754;
    wp::vec_t<3, wp::float32> var_755;
    const wp::float32 var_756 = 0.0;
    wp::vec_t<3, wp::float32> var_757;
    wp::vec_t<3, wp::float32> var_758;
    wp::vec_t<3, wp::float32> var_759;
    wp::int32 var_760;
    wp::int32 var_761;
    wp::vec_t<3, wp::float32> var_762;
    wp::int32 var_763;
    wp::int32 var_764;
    wp::float32 var_765;
    wp::float32 var_766;
    wp::float32 var_767;
    wp::float32 var_768;
    wp::float32 var_769;
    wp::float32 var_770;
    wp::int32 var_771;
    wp::int32 var_772;
    wp::int32 var_773;
    wp::int32 var_774;
    wp::int32 var_775;
    wp::int32 var_776;
    const bool var_777 = true;
    const wp::int32 var_778 = 1;
    wp::int32 var_779;
    const wp::int32 var_780 = 3;
    wp::int32 var_781;
    const wp::int32 var_782 = 2;
    wp::int32 var_783;
    const wp::int32 var_784 = 3;
    wp::int32 var_785;
    bool var_786;
    const wp::int32 var_787 = -1;
    bool var_788;
    const wp::int32 var_789 = -1;
    bool var_790;
    wp::vec_t<3, wp::float32>* var_791;
    wp::vec_t<3, wp::float32>* var_792;
    wp::vec_t<3, wp::float32> var_793;
    const wp::int32 var_794 = 1;
    wp::vec_t<3, wp::float32> var_795;
    const wp::int32 var_796 = 1;
    wp::vec_t<3, wp::float32> var_797;
    wp::float32 var_798;
    wp::float32 var_799;
    const wp::float32 var_800 = 1e-15;
    bool var_801;
    wp::vec_t<3, wp::float32> var_802;
    wp::vec_t<3, wp::float32> var_803;
    bool var_804;
    wp::vec_t<3, wp::float32> var_805;
    wp::vec_t<3, wp::float32> var_806;
    wp::vec_t<3, wp::float32> var_807;
    wp::vec_t<3, wp::float32> var_808;
    wp::vec_t<3, wp::float32> var_809;
    const wp::float32 var_810 = 0.0;
    wp::mat_t<3, 3, wp::float32> var_811;
    const wp::int32 var_812 = 0;
    bool var_813;
    const wp::int32 var_814 = 0;
    wp::float32 var_815;
    const wp::int32 var_816 = 0;
    wp::float32 var_817;
    const wp::int32 var_818 = 0;
    wp::float32 var_819;
    const wp::int32 var_820 = 1;
    wp::float32 var_821;
    const wp::int32 var_822 = 1;
    wp::float32 var_823;
    const wp::int32 var_824 = 1;
    wp::float32 var_825;
    const wp::int32 var_826 = 2;
    wp::float32 var_827;
    const wp::int32 var_828 = 2;
    wp::float32 var_829;
    const wp::int32 var_830 = 2;
    wp::float32 var_831;
    wp::mat_t<3, 3, wp::float32> var_832;
    const wp::int32 var_833 = 1;
    bool var_834;
    const wp::int32 var_835 = 0;
    wp::float32 var_836;
    const wp::int32 var_837 = 0;
    wp::float32 var_838;
    const wp::int32 var_839 = 0;
    wp::float32 var_840;
    const wp::int32 var_841 = 1;
    wp::float32 var_842;
    const wp::int32 var_843 = 1;
    wp::float32 var_844;
    const wp::int32 var_845 = 1;
    wp::float32 var_846;
    const wp::int32 var_847 = 2;
    wp::float32 var_848;
    const wp::int32 var_849 = 2;
    wp::float32 var_850;
    const wp::int32 var_851 = 2;
    wp::float32 var_852;
    wp::mat_t<3, 3, wp::float32> var_853;
    const wp::int32 var_854 = 0;
    wp::float32 var_855;
    const wp::int32 var_856 = 0;
    wp::float32 var_857;
    const wp::int32 var_858 = 0;
    wp::float32 var_859;
    const wp::int32 var_860 = 1;
    wp::float32 var_861;
    const wp::int32 var_862 = 1;
    wp::float32 var_863;
    const wp::int32 var_864 = 1;
    wp::float32 var_865;
    const wp::int32 var_866 = 2;
    wp::float32 var_867;
    const wp::int32 var_868 = 2;
    wp::float32 var_869;
    const wp::int32 var_870 = 2;
    wp::float32 var_871;
    wp::mat_t<3, 3, wp::float32> var_872;
    wp::mat_t<3, 3, wp::float32> var_873;
    wp::mat_t<3, 3, wp::float32> var_874;
    wp::quat_t<wp::float32> var_875;
    //---------
    // forward
    // def _flex_face_kinematics(                                                             <L 518>
    // worldid, face_id = wp.tid()                                                            <L 531>
    builtin_tid2d(var_0, var_1);
    // mapping = flex_face_map[face_id]                                                       <L 533>
    var_2 = wp::address(var_flex_face_map, var_1);
    var_5 = wp::load(var_2, var_flex_face_map, var_4);
    var_3 = wp::copy(var_5);
    // f = mapping[0]                                                                         <L 534>
    var_7 = wp::extract(var_3, var_6);
    // face_elem_idx = mapping[1]                                                             <L 535>
    var_9 = wp::extract(var_3, var_8);
    // order = flex_interp[f]                                                                 <L 537>
    var_10 = wp::address(var_flex_interp, var_7);
    var_13 = wp::load(var_10, var_flex_interp, var_12);
    var_11 = wp::copy(var_13);
    // order_abs = -order                                                                     <L 538>
    var_14 = wp::neg(var_11);
    // cellnum = flex_cellnum[f]                                                              <L 539>
    var_15 = wp::address(var_flex_cellnum, var_7);
    var_18 = wp::load(var_15, var_flex_cellnum, var_17);
    var_16 = wp::copy(var_18);
    // cx = cellnum[0]                                                                        <L 540>
    var_20 = wp::extract(var_16, var_19);
    // cy = cellnum[1]                                                                        <L 541>
    var_22 = wp::extract(var_16, var_21);
    // cz = cellnum[2]                                                                        <L 542>
    var_24 = wp::extract(var_16, var_23);
    // t1 = wp.vec3(0.0)                                                                      <L 543>
    var_26 = wp::vec_t<3, wp::float32>(var_25);
    // t2 = wp.vec3(0.0)                                                                      <L 544>
    var_28 = wp::vec_t<3, wp::float32>(var_27);
    // gidx0 = int(-1)                                                                        <L 545>
    var_30 = wp::int(var_29);
    // gidx1 = int(-1)                                                                        <L 546>
    var_32 = wp::int(var_31);
    // for local_idx in range(9):                                                             <L 547>
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_34 = wp::address(var_flex_face, var_1, var_33);
    var_37 = wp::load(var_34, var_flex_face, var_36);
    var_35 = wp::copy(var_37);
    // if gidx != -1:                                                                         <L 549>
    var_39 = (var_35 != var_38);
    if (var_39) {
        // if local_idx == 0:                                                                 <L 550>
        var_41 = (var_33 == var_40);
        if (var_41) {
            // gidx0 = gidx                                                                   <L 551>
            var_42 = wp::copy(var_35);
        }
        var_43 = wp::where(var_41, var_42, var_30);
        // gidx1 = gidx                                                                       <L 552>
        var_44 = wp::copy(var_35);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_45 = wp::address(var_flexnode_xpos_in, var_0, var_35);
        var_48 = wp::load(var_45, var_flexnode_xpos_in, var_47);
        var_46 = wp::copy(var_48);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_33, var_46);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_50 = wp::add(var_14, var_49);
        var_51 = wp::floordiv(var_33, var_50);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_53 = wp::add(var_14, var_52);
        var_54 = wp::mod(var_33, var_53);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_56 = (var_14 == var_55);
        if (var_56) {
            var_58 = wp::sub(var_51, var_57);
            var_59 = wp::float(var_58);
        }
        else {
            var_62 = wp::float(var_51);
            var_63 = wp::mul(var_61, var_62);
            var_64 = wp::add(var_60, var_63);
        }
        var_65 = wp::where(var_56, var_59, var_64);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_67 = (var_14 == var_66);
        if (var_67) {
            var_69 = wp::sub(var_54, var_68);
            var_70 = wp::float(var_69);
        }
        else {
            var_73 = wp::float(var_54);
            var_74 = wp::mul(var_72, var_73);
            var_75 = wp::add(var_71, var_74);
        }
        var_76 = wp::where(var_67, var_70, var_75);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_78 = (var_14 == var_77);
        if (var_78) {
            var_80 = (var_51 == var_79);
            var_83 = wp::where(var_80, var_81, var_82);
        }
        else {
        }
        var_85 = wp::where(var_78, var_83, var_84);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_87 = (var_14 == var_86);
        if (var_87) {
            var_89 = (var_54 == var_88);
            var_92 = wp::where(var_89, var_90, var_91);
        }
        else {
        }
        var_94 = wp::where(var_87, var_92, var_93);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_95 = wp::mul(var_65, var_94);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_96 = wp::mul(var_85, var_76);
        // t1 += node_pos * grad0                                                             <L 568>
        var_97 = wp::mul(var_46, var_95);
        var_98 = wp::add(var_26, var_97);
        // t2 += node_pos * grad1                                                             <L 569>
        var_99 = wp::mul(var_46, var_96);
        var_100 = wp::add(var_28, var_99);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_102 = wp::vec_t<3, wp::float32>(var_101);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_33, var_102);
    }
    var_103 = wp::where(var_39, var_98, var_26);
    var_104 = wp::where(var_39, var_100, var_28);
    var_105 = wp::where(var_39, var_43, var_30);
    var_106 = wp::where(var_39, var_44, var_32);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_108 = wp::address(var_flex_face, var_1, var_107);
    var_111 = wp::load(var_108, var_flex_face, var_110);
    var_109 = wp::copy(var_111);
    // if gidx != -1:                                                                         <L 549>
    var_113 = (var_109 != var_112);
    if (var_113) {
        // if local_idx == 0:                                                                 <L 550>
        var_115 = (var_107 == var_114);
        if (var_115) {
            // gidx0 = gidx                                                                   <L 551>
            var_116 = wp::copy(var_109);
        }
        var_117 = wp::where(var_115, var_116, var_105);
        // gidx1 = gidx                                                                       <L 552>
        var_118 = wp::copy(var_109);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_119 = wp::address(var_flexnode_xpos_in, var_0, var_109);
        var_122 = wp::load(var_119, var_flexnode_xpos_in, var_121);
        var_120 = wp::copy(var_122);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_107, var_120);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_124 = wp::add(var_14, var_123);
        var_125 = wp::floordiv(var_107, var_124);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_127 = wp::add(var_14, var_126);
        var_128 = wp::mod(var_107, var_127);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_130 = (var_14 == var_129);
        if (var_130) {
            var_132 = wp::sub(var_125, var_131);
            var_133 = wp::float(var_132);
        }
        else {
            var_136 = wp::float(var_125);
            var_137 = wp::mul(var_135, var_136);
            var_138 = wp::add(var_134, var_137);
        }
        var_139 = wp::where(var_130, var_133, var_138);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_141 = (var_14 == var_140);
        if (var_141) {
            var_143 = wp::sub(var_128, var_142);
            var_144 = wp::float(var_143);
        }
        else {
            var_147 = wp::float(var_128);
            var_148 = wp::mul(var_146, var_147);
            var_149 = wp::add(var_145, var_148);
        }
        var_150 = wp::where(var_141, var_144, var_149);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_152 = (var_14 == var_151);
        if (var_152) {
            var_154 = (var_125 == var_153);
            var_157 = wp::where(var_154, var_155, var_156);
        }
        else {
        }
        var_159 = wp::where(var_152, var_157, var_158);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_161 = (var_14 == var_160);
        if (var_161) {
            var_163 = (var_128 == var_162);
            var_166 = wp::where(var_163, var_164, var_165);
        }
        else {
        }
        var_168 = wp::where(var_161, var_166, var_167);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_169 = wp::mul(var_139, var_168);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_170 = wp::mul(var_159, var_150);
        // t1 += node_pos * grad0                                                             <L 568>
        var_171 = wp::mul(var_120, var_169);
        var_172 = wp::add(var_103, var_171);
        // t2 += node_pos * grad1                                                             <L 569>
        var_173 = wp::mul(var_120, var_170);
        var_174 = wp::add(var_104, var_173);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_176 = wp::vec_t<3, wp::float32>(var_175);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_107, var_176);
    }
    var_177 = wp::where(var_113, var_172, var_103);
    var_178 = wp::where(var_113, var_174, var_104);
    var_179 = wp::where(var_113, var_117, var_105);
    var_180 = wp::where(var_113, var_118, var_106);
    var_181 = wp::where(var_113, var_120, var_46);
    var_182 = wp::where(var_113, var_125, var_51);
    var_183 = wp::where(var_113, var_128, var_54);
    var_184 = wp::where(var_113, var_139, var_65);
    var_185 = wp::where(var_113, var_150, var_76);
    var_186 = wp::where(var_113, var_159, var_85);
    var_187 = wp::where(var_113, var_168, var_94);
    var_188 = wp::where(var_113, var_169, var_95);
    var_189 = wp::where(var_113, var_170, var_96);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_191 = wp::address(var_flex_face, var_1, var_190);
    var_194 = wp::load(var_191, var_flex_face, var_193);
    var_192 = wp::copy(var_194);
    // if gidx != -1:                                                                         <L 549>
    var_196 = (var_192 != var_195);
    if (var_196) {
        // if local_idx == 0:                                                                 <L 550>
        var_198 = (var_190 == var_197);
        if (var_198) {
            // gidx0 = gidx                                                                   <L 551>
            var_199 = wp::copy(var_192);
        }
        var_200 = wp::where(var_198, var_199, var_179);
        // gidx1 = gidx                                                                       <L 552>
        var_201 = wp::copy(var_192);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_202 = wp::address(var_flexnode_xpos_in, var_0, var_192);
        var_205 = wp::load(var_202, var_flexnode_xpos_in, var_204);
        var_203 = wp::copy(var_205);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_190, var_203);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_207 = wp::add(var_14, var_206);
        var_208 = wp::floordiv(var_190, var_207);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_210 = wp::add(var_14, var_209);
        var_211 = wp::mod(var_190, var_210);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_213 = (var_14 == var_212);
        if (var_213) {
            var_215 = wp::sub(var_208, var_214);
            var_216 = wp::float(var_215);
        }
        else {
            var_219 = wp::float(var_208);
            var_220 = wp::mul(var_218, var_219);
            var_221 = wp::add(var_217, var_220);
        }
        var_222 = wp::where(var_213, var_216, var_221);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_224 = (var_14 == var_223);
        if (var_224) {
            var_226 = wp::sub(var_211, var_225);
            var_227 = wp::float(var_226);
        }
        else {
            var_230 = wp::float(var_211);
            var_231 = wp::mul(var_229, var_230);
            var_232 = wp::add(var_228, var_231);
        }
        var_233 = wp::where(var_224, var_227, var_232);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_235 = (var_14 == var_234);
        if (var_235) {
            var_237 = (var_208 == var_236);
            var_240 = wp::where(var_237, var_238, var_239);
        }
        else {
        }
        var_242 = wp::where(var_235, var_240, var_241);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_244 = (var_14 == var_243);
        if (var_244) {
            var_246 = (var_211 == var_245);
            var_249 = wp::where(var_246, var_247, var_248);
        }
        else {
        }
        var_251 = wp::where(var_244, var_249, var_250);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_252 = wp::mul(var_222, var_251);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_253 = wp::mul(var_242, var_233);
        // t1 += node_pos * grad0                                                             <L 568>
        var_254 = wp::mul(var_203, var_252);
        var_255 = wp::add(var_177, var_254);
        // t2 += node_pos * grad1                                                             <L 569>
        var_256 = wp::mul(var_203, var_253);
        var_257 = wp::add(var_178, var_256);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_259 = wp::vec_t<3, wp::float32>(var_258);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_190, var_259);
    }
    var_260 = wp::where(var_196, var_255, var_177);
    var_261 = wp::where(var_196, var_257, var_178);
    var_262 = wp::where(var_196, var_200, var_179);
    var_263 = wp::where(var_196, var_201, var_180);
    var_264 = wp::where(var_196, var_203, var_181);
    var_265 = wp::where(var_196, var_208, var_182);
    var_266 = wp::where(var_196, var_211, var_183);
    var_267 = wp::where(var_196, var_222, var_184);
    var_268 = wp::where(var_196, var_233, var_185);
    var_269 = wp::where(var_196, var_242, var_186);
    var_270 = wp::where(var_196, var_251, var_187);
    var_271 = wp::where(var_196, var_252, var_188);
    var_272 = wp::where(var_196, var_253, var_189);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_274 = wp::address(var_flex_face, var_1, var_273);
    var_277 = wp::load(var_274, var_flex_face, var_276);
    var_275 = wp::copy(var_277);
    // if gidx != -1:                                                                         <L 549>
    var_279 = (var_275 != var_278);
    if (var_279) {
        // if local_idx == 0:                                                                 <L 550>
        var_281 = (var_273 == var_280);
        if (var_281) {
            // gidx0 = gidx                                                                   <L 551>
            var_282 = wp::copy(var_275);
        }
        var_283 = wp::where(var_281, var_282, var_262);
        // gidx1 = gidx                                                                       <L 552>
        var_284 = wp::copy(var_275);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_285 = wp::address(var_flexnode_xpos_in, var_0, var_275);
        var_288 = wp::load(var_285, var_flexnode_xpos_in, var_287);
        var_286 = wp::copy(var_288);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_273, var_286);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_290 = wp::add(var_14, var_289);
        var_291 = wp::floordiv(var_273, var_290);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_293 = wp::add(var_14, var_292);
        var_294 = wp::mod(var_273, var_293);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_296 = (var_14 == var_295);
        if (var_296) {
            var_298 = wp::sub(var_291, var_297);
            var_299 = wp::float(var_298);
        }
        else {
            var_302 = wp::float(var_291);
            var_303 = wp::mul(var_301, var_302);
            var_304 = wp::add(var_300, var_303);
        }
        var_305 = wp::where(var_296, var_299, var_304);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_307 = (var_14 == var_306);
        if (var_307) {
            var_309 = wp::sub(var_294, var_308);
            var_310 = wp::float(var_309);
        }
        else {
            var_313 = wp::float(var_294);
            var_314 = wp::mul(var_312, var_313);
            var_315 = wp::add(var_311, var_314);
        }
        var_316 = wp::where(var_307, var_310, var_315);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_318 = (var_14 == var_317);
        if (var_318) {
            var_320 = (var_291 == var_319);
            var_323 = wp::where(var_320, var_321, var_322);
        }
        else {
        }
        var_325 = wp::where(var_318, var_323, var_324);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_327 = (var_14 == var_326);
        if (var_327) {
            var_329 = (var_294 == var_328);
            var_332 = wp::where(var_329, var_330, var_331);
        }
        else {
        }
        var_334 = wp::where(var_327, var_332, var_333);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_335 = wp::mul(var_305, var_334);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_336 = wp::mul(var_325, var_316);
        // t1 += node_pos * grad0                                                             <L 568>
        var_337 = wp::mul(var_286, var_335);
        var_338 = wp::add(var_260, var_337);
        // t2 += node_pos * grad1                                                             <L 569>
        var_339 = wp::mul(var_286, var_336);
        var_340 = wp::add(var_261, var_339);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_342 = wp::vec_t<3, wp::float32>(var_341);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_273, var_342);
    }
    var_343 = wp::where(var_279, var_338, var_260);
    var_344 = wp::where(var_279, var_340, var_261);
    var_345 = wp::where(var_279, var_283, var_262);
    var_346 = wp::where(var_279, var_284, var_263);
    var_347 = wp::where(var_279, var_286, var_264);
    var_348 = wp::where(var_279, var_291, var_265);
    var_349 = wp::where(var_279, var_294, var_266);
    var_350 = wp::where(var_279, var_305, var_267);
    var_351 = wp::where(var_279, var_316, var_268);
    var_352 = wp::where(var_279, var_325, var_269);
    var_353 = wp::where(var_279, var_334, var_270);
    var_354 = wp::where(var_279, var_335, var_271);
    var_355 = wp::where(var_279, var_336, var_272);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_357 = wp::address(var_flex_face, var_1, var_356);
    var_360 = wp::load(var_357, var_flex_face, var_359);
    var_358 = wp::copy(var_360);
    // if gidx != -1:                                                                         <L 549>
    var_362 = (var_358 != var_361);
    if (var_362) {
        // if local_idx == 0:                                                                 <L 550>
        var_364 = (var_356 == var_363);
        if (var_364) {
            // gidx0 = gidx                                                                   <L 551>
            var_365 = wp::copy(var_358);
        }
        var_366 = wp::where(var_364, var_365, var_345);
        // gidx1 = gidx                                                                       <L 552>
        var_367 = wp::copy(var_358);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_368 = wp::address(var_flexnode_xpos_in, var_0, var_358);
        var_371 = wp::load(var_368, var_flexnode_xpos_in, var_370);
        var_369 = wp::copy(var_371);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_356, var_369);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_373 = wp::add(var_14, var_372);
        var_374 = wp::floordiv(var_356, var_373);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_376 = wp::add(var_14, var_375);
        var_377 = wp::mod(var_356, var_376);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_379 = (var_14 == var_378);
        if (var_379) {
            var_381 = wp::sub(var_374, var_380);
            var_382 = wp::float(var_381);
        }
        else {
            var_385 = wp::float(var_374);
            var_386 = wp::mul(var_384, var_385);
            var_387 = wp::add(var_383, var_386);
        }
        var_388 = wp::where(var_379, var_382, var_387);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_390 = (var_14 == var_389);
        if (var_390) {
            var_392 = wp::sub(var_377, var_391);
            var_393 = wp::float(var_392);
        }
        else {
            var_396 = wp::float(var_377);
            var_397 = wp::mul(var_395, var_396);
            var_398 = wp::add(var_394, var_397);
        }
        var_399 = wp::where(var_390, var_393, var_398);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_401 = (var_14 == var_400);
        if (var_401) {
            var_403 = (var_374 == var_402);
            var_406 = wp::where(var_403, var_404, var_405);
        }
        else {
        }
        var_408 = wp::where(var_401, var_406, var_407);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_410 = (var_14 == var_409);
        if (var_410) {
            var_412 = (var_377 == var_411);
            var_415 = wp::where(var_412, var_413, var_414);
        }
        else {
        }
        var_417 = wp::where(var_410, var_415, var_416);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_418 = wp::mul(var_388, var_417);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_419 = wp::mul(var_408, var_399);
        // t1 += node_pos * grad0                                                             <L 568>
        var_420 = wp::mul(var_369, var_418);
        var_421 = wp::add(var_343, var_420);
        // t2 += node_pos * grad1                                                             <L 569>
        var_422 = wp::mul(var_369, var_419);
        var_423 = wp::add(var_344, var_422);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_425 = wp::vec_t<3, wp::float32>(var_424);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_356, var_425);
    }
    var_426 = wp::where(var_362, var_421, var_343);
    var_427 = wp::where(var_362, var_423, var_344);
    var_428 = wp::where(var_362, var_366, var_345);
    var_429 = wp::where(var_362, var_367, var_346);
    var_430 = wp::where(var_362, var_369, var_347);
    var_431 = wp::where(var_362, var_374, var_348);
    var_432 = wp::where(var_362, var_377, var_349);
    var_433 = wp::where(var_362, var_388, var_350);
    var_434 = wp::where(var_362, var_399, var_351);
    var_435 = wp::where(var_362, var_408, var_352);
    var_436 = wp::where(var_362, var_417, var_353);
    var_437 = wp::where(var_362, var_418, var_354);
    var_438 = wp::where(var_362, var_419, var_355);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_440 = wp::address(var_flex_face, var_1, var_439);
    var_443 = wp::load(var_440, var_flex_face, var_442);
    var_441 = wp::copy(var_443);
    // if gidx != -1:                                                                         <L 549>
    var_445 = (var_441 != var_444);
    if (var_445) {
        // if local_idx == 0:                                                                 <L 550>
        var_447 = (var_439 == var_446);
        if (var_447) {
            // gidx0 = gidx                                                                   <L 551>
            var_448 = wp::copy(var_441);
        }
        var_449 = wp::where(var_447, var_448, var_428);
        // gidx1 = gidx                                                                       <L 552>
        var_450 = wp::copy(var_441);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_451 = wp::address(var_flexnode_xpos_in, var_0, var_441);
        var_454 = wp::load(var_451, var_flexnode_xpos_in, var_453);
        var_452 = wp::copy(var_454);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_439, var_452);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_456 = wp::add(var_14, var_455);
        var_457 = wp::floordiv(var_439, var_456);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_459 = wp::add(var_14, var_458);
        var_460 = wp::mod(var_439, var_459);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_462 = (var_14 == var_461);
        if (var_462) {
            var_464 = wp::sub(var_457, var_463);
            var_465 = wp::float(var_464);
        }
        else {
            var_468 = wp::float(var_457);
            var_469 = wp::mul(var_467, var_468);
            var_470 = wp::add(var_466, var_469);
        }
        var_471 = wp::where(var_462, var_465, var_470);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_473 = (var_14 == var_472);
        if (var_473) {
            var_475 = wp::sub(var_460, var_474);
            var_476 = wp::float(var_475);
        }
        else {
            var_479 = wp::float(var_460);
            var_480 = wp::mul(var_478, var_479);
            var_481 = wp::add(var_477, var_480);
        }
        var_482 = wp::where(var_473, var_476, var_481);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_484 = (var_14 == var_483);
        if (var_484) {
            var_486 = (var_457 == var_485);
            var_489 = wp::where(var_486, var_487, var_488);
        }
        else {
        }
        var_491 = wp::where(var_484, var_489, var_490);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_493 = (var_14 == var_492);
        if (var_493) {
            var_495 = (var_460 == var_494);
            var_498 = wp::where(var_495, var_496, var_497);
        }
        else {
        }
        var_500 = wp::where(var_493, var_498, var_499);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_501 = wp::mul(var_471, var_500);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_502 = wp::mul(var_491, var_482);
        // t1 += node_pos * grad0                                                             <L 568>
        var_503 = wp::mul(var_452, var_501);
        var_504 = wp::add(var_426, var_503);
        // t2 += node_pos * grad1                                                             <L 569>
        var_505 = wp::mul(var_452, var_502);
        var_506 = wp::add(var_427, var_505);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_508 = wp::vec_t<3, wp::float32>(var_507);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_439, var_508);
    }
    var_509 = wp::where(var_445, var_504, var_426);
    var_510 = wp::where(var_445, var_506, var_427);
    var_511 = wp::where(var_445, var_449, var_428);
    var_512 = wp::where(var_445, var_450, var_429);
    var_513 = wp::where(var_445, var_452, var_430);
    var_514 = wp::where(var_445, var_457, var_431);
    var_515 = wp::where(var_445, var_460, var_432);
    var_516 = wp::where(var_445, var_471, var_433);
    var_517 = wp::where(var_445, var_482, var_434);
    var_518 = wp::where(var_445, var_491, var_435);
    var_519 = wp::where(var_445, var_500, var_436);
    var_520 = wp::where(var_445, var_501, var_437);
    var_521 = wp::where(var_445, var_502, var_438);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_523 = wp::address(var_flex_face, var_1, var_522);
    var_526 = wp::load(var_523, var_flex_face, var_525);
    var_524 = wp::copy(var_526);
    // if gidx != -1:                                                                         <L 549>
    var_528 = (var_524 != var_527);
    if (var_528) {
        // if local_idx == 0:                                                                 <L 550>
        var_530 = (var_522 == var_529);
        if (var_530) {
            // gidx0 = gidx                                                                   <L 551>
            var_531 = wp::copy(var_524);
        }
        var_532 = wp::where(var_530, var_531, var_511);
        // gidx1 = gidx                                                                       <L 552>
        var_533 = wp::copy(var_524);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_534 = wp::address(var_flexnode_xpos_in, var_0, var_524);
        var_537 = wp::load(var_534, var_flexnode_xpos_in, var_536);
        var_535 = wp::copy(var_537);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_522, var_535);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_539 = wp::add(var_14, var_538);
        var_540 = wp::floordiv(var_522, var_539);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_542 = wp::add(var_14, var_541);
        var_543 = wp::mod(var_522, var_542);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_545 = (var_14 == var_544);
        if (var_545) {
            var_547 = wp::sub(var_540, var_546);
            var_548 = wp::float(var_547);
        }
        else {
            var_551 = wp::float(var_540);
            var_552 = wp::mul(var_550, var_551);
            var_553 = wp::add(var_549, var_552);
        }
        var_554 = wp::where(var_545, var_548, var_553);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_556 = (var_14 == var_555);
        if (var_556) {
            var_558 = wp::sub(var_543, var_557);
            var_559 = wp::float(var_558);
        }
        else {
            var_562 = wp::float(var_543);
            var_563 = wp::mul(var_561, var_562);
            var_564 = wp::add(var_560, var_563);
        }
        var_565 = wp::where(var_556, var_559, var_564);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_567 = (var_14 == var_566);
        if (var_567) {
            var_569 = (var_540 == var_568);
            var_572 = wp::where(var_569, var_570, var_571);
        }
        else {
        }
        var_574 = wp::where(var_567, var_572, var_573);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_576 = (var_14 == var_575);
        if (var_576) {
            var_578 = (var_543 == var_577);
            var_581 = wp::where(var_578, var_579, var_580);
        }
        else {
        }
        var_583 = wp::where(var_576, var_581, var_582);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_584 = wp::mul(var_554, var_583);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_585 = wp::mul(var_574, var_565);
        // t1 += node_pos * grad0                                                             <L 568>
        var_586 = wp::mul(var_535, var_584);
        var_587 = wp::add(var_509, var_586);
        // t2 += node_pos * grad1                                                             <L 569>
        var_588 = wp::mul(var_535, var_585);
        var_589 = wp::add(var_510, var_588);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_591 = wp::vec_t<3, wp::float32>(var_590);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_522, var_591);
    }
    var_592 = wp::where(var_528, var_587, var_509);
    var_593 = wp::where(var_528, var_589, var_510);
    var_594 = wp::where(var_528, var_532, var_511);
    var_595 = wp::where(var_528, var_533, var_512);
    var_596 = wp::where(var_528, var_535, var_513);
    var_597 = wp::where(var_528, var_540, var_514);
    var_598 = wp::where(var_528, var_543, var_515);
    var_599 = wp::where(var_528, var_554, var_516);
    var_600 = wp::where(var_528, var_565, var_517);
    var_601 = wp::where(var_528, var_574, var_518);
    var_602 = wp::where(var_528, var_583, var_519);
    var_603 = wp::where(var_528, var_584, var_520);
    var_604 = wp::where(var_528, var_585, var_521);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_606 = wp::address(var_flex_face, var_1, var_605);
    var_609 = wp::load(var_606, var_flex_face, var_608);
    var_607 = wp::copy(var_609);
    // if gidx != -1:                                                                         <L 549>
    var_611 = (var_607 != var_610);
    if (var_611) {
        // if local_idx == 0:                                                                 <L 550>
        var_613 = (var_605 == var_612);
        if (var_613) {
            // gidx0 = gidx                                                                   <L 551>
            var_614 = wp::copy(var_607);
        }
        var_615 = wp::where(var_613, var_614, var_594);
        // gidx1 = gidx                                                                       <L 552>
        var_616 = wp::copy(var_607);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_617 = wp::address(var_flexnode_xpos_in, var_0, var_607);
        var_620 = wp::load(var_617, var_flexnode_xpos_in, var_619);
        var_618 = wp::copy(var_620);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_605, var_618);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_622 = wp::add(var_14, var_621);
        var_623 = wp::floordiv(var_605, var_622);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_625 = wp::add(var_14, var_624);
        var_626 = wp::mod(var_605, var_625);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_628 = (var_14 == var_627);
        if (var_628) {
            var_630 = wp::sub(var_623, var_629);
            var_631 = wp::float(var_630);
        }
        else {
            var_634 = wp::float(var_623);
            var_635 = wp::mul(var_633, var_634);
            var_636 = wp::add(var_632, var_635);
        }
        var_637 = wp::where(var_628, var_631, var_636);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_639 = (var_14 == var_638);
        if (var_639) {
            var_641 = wp::sub(var_626, var_640);
            var_642 = wp::float(var_641);
        }
        else {
            var_645 = wp::float(var_626);
            var_646 = wp::mul(var_644, var_645);
            var_647 = wp::add(var_643, var_646);
        }
        var_648 = wp::where(var_639, var_642, var_647);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_650 = (var_14 == var_649);
        if (var_650) {
            var_652 = (var_623 == var_651);
            var_655 = wp::where(var_652, var_653, var_654);
        }
        else {
        }
        var_657 = wp::where(var_650, var_655, var_656);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_659 = (var_14 == var_658);
        if (var_659) {
            var_661 = (var_626 == var_660);
            var_664 = wp::where(var_661, var_662, var_663);
        }
        else {
        }
        var_666 = wp::where(var_659, var_664, var_665);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_667 = wp::mul(var_637, var_666);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_668 = wp::mul(var_657, var_648);
        // t1 += node_pos * grad0                                                             <L 568>
        var_669 = wp::mul(var_618, var_667);
        var_670 = wp::add(var_592, var_669);
        // t2 += node_pos * grad1                                                             <L 569>
        var_671 = wp::mul(var_618, var_668);
        var_672 = wp::add(var_593, var_671);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_674 = wp::vec_t<3, wp::float32>(var_673);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_605, var_674);
    }
    var_675 = wp::where(var_611, var_670, var_592);
    var_676 = wp::where(var_611, var_672, var_593);
    var_677 = wp::where(var_611, var_615, var_594);
    var_678 = wp::where(var_611, var_616, var_595);
    var_679 = wp::where(var_611, var_618, var_596);
    var_680 = wp::where(var_611, var_623, var_597);
    var_681 = wp::where(var_611, var_626, var_598);
    var_682 = wp::where(var_611, var_637, var_599);
    var_683 = wp::where(var_611, var_648, var_600);
    var_684 = wp::where(var_611, var_657, var_601);
    var_685 = wp::where(var_611, var_666, var_602);
    var_686 = wp::where(var_611, var_667, var_603);
    var_687 = wp::where(var_611, var_668, var_604);
    // gidx = flex_face[face_id, local_idx]                                                   <L 548>
    var_689 = wp::address(var_flex_face, var_1, var_688);
    var_692 = wp::load(var_689, var_flex_face, var_691);
    var_690 = wp::copy(var_692);
    // if gidx != -1:                                                                         <L 549>
    var_694 = (var_690 != var_693);
    if (var_694) {
        // if local_idx == 0:                                                                 <L 550>
        var_696 = (var_688 == var_695);
        if (var_696) {
            // gidx0 = gidx                                                                   <L 551>
            var_697 = wp::copy(var_690);
        }
        var_698 = wp::where(var_696, var_697, var_677);
        // gidx1 = gidx                                                                       <L 552>
        var_699 = wp::copy(var_690);
        // node_pos = flexnode_xpos_in[worldid, gidx]                                         <L 553>
        var_700 = wp::address(var_flexnode_xpos_in, var_0, var_690);
        var_703 = wp::load(var_700, var_flexnode_xpos_in, var_702);
        var_701 = wp::copy(var_703);
        // face_xpos_out[worldid, face_id, local_idx] = node_pos                              <L 555>
        wp::array_store(var_face_xpos_out, var_0, var_1, var_688, var_701);
        // l0 = local_idx // (order_abs + 1)                                                  <L 557>
        var_705 = wp::add(var_14, var_704);
        var_706 = wp::floordiv(var_688, var_705);
        // l1 = local_idx % (order_abs + 1)                                                   <L 558>
        var_708 = wp::add(var_14, var_707);
        var_709 = wp::mod(var_688, var_708);
        // dphi0 = float(l0 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l0))              <L 560>
        var_711 = (var_14 == var_710);
        if (var_711) {
            var_713 = wp::sub(var_706, var_712);
            var_714 = wp::float(var_713);
        }
        else {
            var_717 = wp::float(var_706);
            var_718 = wp::mul(var_716, var_717);
            var_719 = wp::add(var_715, var_718);
        }
        var_720 = wp::where(var_711, var_714, var_719);
        // dphi1 = float(l1 - 1) if order_abs == 2 else (-1.0 + 2.0 * float(l1))              <L 561>
        var_722 = (var_14 == var_721);
        if (var_722) {
            var_724 = wp::sub(var_709, var_723);
            var_725 = wp::float(var_724);
        }
        else {
            var_728 = wp::float(var_709);
            var_729 = wp::mul(var_727, var_728);
            var_730 = wp::add(var_726, var_729);
        }
        var_731 = wp::where(var_722, var_725, var_730);
        // phi0 = wp.where(l0 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 562>
        var_733 = (var_14 == var_732);
        if (var_733) {
            var_735 = (var_706 == var_734);
            var_738 = wp::where(var_735, var_736, var_737);
        }
        else {
        }
        var_740 = wp::where(var_733, var_738, var_739);
        // phi1 = wp.where(l1 == 1, 1.0, 0.0) if order_abs == 2 else 0.5                      <L 563>
        var_742 = (var_14 == var_741);
        if (var_742) {
            var_744 = (var_709 == var_743);
            var_747 = wp::where(var_744, var_745, var_746);
        }
        else {
        }
        var_749 = wp::where(var_742, var_747, var_748);
        // grad0 = dphi0 * phi1                                                               <L 565>
        var_750 = wp::mul(var_720, var_749);
        // grad1 = phi0 * dphi1                                                               <L 566>
        var_751 = wp::mul(var_740, var_731);
        // t1 += node_pos * grad0                                                             <L 568>
        var_752 = wp::mul(var_701, var_750);
        var_753 = wp::add(var_675, var_752);
        // t2 += node_pos * grad1                                                             <L 569>
        var_754 = wp::mul(var_701, var_751);
        var_755 = wp::add(var_676, var_754);
    }
    else {
        // face_xpos_out[worldid, face_id, local_idx] = wp.vec3(0.0)                          <L 571>
        var_757 = wp::vec_t<3, wp::float32>(var_756);
        wp::array_store(var_face_xpos_out, var_0, var_1, var_688, var_757);
    }
    var_758 = wp::where(var_694, var_753, var_675);
    var_759 = wp::where(var_694, var_755, var_676);
    var_760 = wp::where(var_694, var_698, var_677);
    var_761 = wp::where(var_694, var_699, var_678);
    var_762 = wp::where(var_694, var_701, var_679);
    var_763 = wp::where(var_694, var_706, var_680);
    var_764 = wp::where(var_694, var_709, var_681);
    var_765 = wp::where(var_694, var_720, var_682);
    var_766 = wp::where(var_694, var_731, var_683);
    var_767 = wp::where(var_694, var_740, var_684);
    var_768 = wp::where(var_694, var_749, var_685);
    var_769 = wp::where(var_694, var_750, var_686);
    var_770 = wp::where(var_694, var_751, var_687);
    // normal_axis, _, _, _, _, _ = support.get_face_metadata(cx, cy, cz, face_elem_idx, order_abs)       <L 573>
    get_face_metadata_0(var_20, var_22, var_24, var_9, var_14, var_771, var_772, var_773, var_774, var_775, var_776);
    // if wp.static(FLEX_INTERP_PHYS_JAC):                                                    <L 574>
    // axis0 = (normal_axis + 1) % 3                                                          <L 575>
    var_779 = wp::add(var_771, var_778);
    var_781 = wp::mod(var_779, var_780);
    // axis1 = (normal_axis + 2) % 3                                                          <L 576>
    var_783 = wp::add(var_771, var_782);
    var_785 = wp::mod(var_783, var_784);
    // if gidx0 != -1 and gidx1 != -1:                                                        <L 577>
    var_788 = (var_760 != var_787);
    var_786 = var_788;
    if (var_786) {
        var_790 = (var_761 != var_789);
        var_786 = var_786 && var_790;
    }
    if (var_786) {
        // dref = flex_node0[gidx1] - flex_node0[gidx0]                                       <L 578>
        var_791 = wp::address(var_flex_node0, var_761);
        var_792 = wp::address(var_flex_node0, var_760);
        var_795 = wp::load(var_791, var_flex_node0, var_794);
        var_797 = wp::load(var_792, var_flex_node0, var_796);
        var_793 = wp::sub(var_795, var_797);
        // d0 = dref[axis0]                                                                   <L 579>
        var_798 = wp::extract(var_793, var_781);
        // d1 = dref[axis1]                                                                   <L 580>
        var_799 = wp::extract(var_793, var_785);
        // if d0 > MJ_MINVAL:                                                                 <L 581>
        var_801 = (var_798 > var_800);
        if (var_801) {
            // t1 = t1 / d0                                                                   <L 582>
            var_802 = wp::div(var_758, var_798);
        }
        var_803 = wp::where(var_801, var_802, var_758);
        // if d1 > MJ_MINVAL:                                                                 <L 583>
        var_804 = (var_799 > var_800);
        if (var_804) {
            // t2 = t2 / d1                                                                   <L 584>
            var_805 = wp::div(var_759, var_799);
        }
        var_806 = wp::where(var_804, var_805, var_759);
    }
    var_807 = wp::where(var_786, var_803, var_758);
    var_808 = wp::where(var_786, var_806, var_759);
    // normal = wp.cross(t1, t2)                                                              <L 586>
    var_809 = wp::cross(var_807, var_808);
    // F = wp.mat33(0.0)                                                                      <L 588>
    var_811 = wp::mat_t<3, 3, wp::float32>(var_810);
    // if normal_axis == 0:                                                                   <L 589>
    var_813 = (var_771 == var_812);
    if (var_813) {
        // F = wp.mat33(                                                                      <L 590>
        // normal[0],                                                                         <L 591>
        var_815 = wp::extract(var_809, var_814);
        // t1[0],                                                                             <L 592>
        var_817 = wp::extract(var_807, var_816);
        // t2[0],                                                                             <L 593>
        var_819 = wp::extract(var_808, var_818);
        // normal[1],                                                                         <L 594>
        var_821 = wp::extract(var_809, var_820);
        // t1[1],                                                                             <L 595>
        var_823 = wp::extract(var_807, var_822);
        // t2[1],                                                                             <L 596>
        var_825 = wp::extract(var_808, var_824);
        // normal[2],                                                                         <L 597>
        var_827 = wp::extract(var_809, var_826);
        // t1[2],                                                                             <L 598>
        var_829 = wp::extract(var_807, var_828);
        // t2[2],                                                                             <L 599>
        var_831 = wp::extract(var_808, var_830);
        var_832 = wp::mat_t<3, 3, wp::float32>(var_815, var_817, var_819, var_821, var_823, var_825, var_827, var_829, var_831);
    }
    else {
        // elif normal_axis == 1:                                                             <L 601>
        var_834 = (var_771 == var_833);
        if (var_834) {
            // F = wp.mat33(                                                                  <L 602>
            // t2[0],                                                                         <L 603>
            var_836 = wp::extract(var_808, var_835);
            // normal[0],                                                                     <L 604>
            var_838 = wp::extract(var_809, var_837);
            // t1[0],                                                                         <L 605>
            var_840 = wp::extract(var_807, var_839);
            // t2[1],                                                                         <L 606>
            var_842 = wp::extract(var_808, var_841);
            // normal[1],                                                                     <L 607>
            var_844 = wp::extract(var_809, var_843);
            // t1[1],                                                                         <L 608>
            var_846 = wp::extract(var_807, var_845);
            // t2[2],                                                                         <L 609>
            var_848 = wp::extract(var_808, var_847);
            // normal[2],                                                                     <L 610>
            var_850 = wp::extract(var_809, var_849);
            // t1[2],                                                                         <L 611>
            var_852 = wp::extract(var_807, var_851);
            var_853 = wp::mat_t<3, 3, wp::float32>(var_836, var_838, var_840, var_842, var_844, var_846, var_848, var_850, var_852);
        }
        else {
            // F = wp.mat33(                                                                  <L 614>
            // t1[0],                                                                         <L 615>
            var_855 = wp::extract(var_807, var_854);
            // t2[0],                                                                         <L 616>
            var_857 = wp::extract(var_808, var_856);
            // normal[0],                                                                     <L 617>
            var_859 = wp::extract(var_809, var_858);
            // t1[1],                                                                         <L 618>
            var_861 = wp::extract(var_807, var_860);
            // t2[1],                                                                         <L 619>
            var_863 = wp::extract(var_808, var_862);
            // normal[1],                                                                     <L 620>
            var_865 = wp::extract(var_809, var_864);
            // t1[2],                                                                         <L 621>
            var_867 = wp::extract(var_807, var_866);
            // t2[2],                                                                         <L 622>
            var_869 = wp::extract(var_808, var_868);
            // normal[2],                                                                     <L 623>
            var_871 = wp::extract(var_809, var_870);
            var_872 = wp::mat_t<3, 3, wp::float32>(var_855, var_857, var_859, var_861, var_863, var_865, var_867, var_869, var_871);
        }
        var_873 = wp::where(var_834, var_853, var_872);
    }
    var_874 = wp::where(var_813, var_832, var_873);
    // face_quat_out[worldid, face_id] = support.mat33_to_quat_polar(F)                       <L 626>
    var_875 = mat33_to_quat_polar_0(var_874);
    wp::array_store(var_face_quat_out, var_0, var_1, var_875);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _flex_face_kinematics_70ee0859_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_face_kinematics_70ee0859 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _flex_face_kinematics_70ee0859_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _flex_face_kinematics_70ee0859_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _flex_face_kinematics_70ee0859_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_face_kinematics_70ee0859 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _flex_face_kinematics_70ee0859_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _flex_face_kinematics_70ee0859_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_face_kinematics_70ee0859 *_wp_args)
{
    _flex_face_kinematics_70ee0859_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cfrc_subtree_746339a4 {
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_body_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_int_out;
};


template <bool wp_linear_contiguous>
static void _cfrc_subtree_746339a4_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cfrc_subtree_746339a4 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_body_in = _wp_args->cfrc_body_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_int_out = _wp_args->cfrc_int_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::vec_t<6, wp::float32>* var_4;
    wp::vec_t<6, wp::float32> var_5;
    const wp::int32 var_6 = 2;
    wp::vec_t<6, wp::float32> var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::range_t var_14;
    wp::int32 var_15;
    wp::vec_t<6, wp::float32>* var_16;
    wp::vec_t<6, wp::float32> var_17;
    const wp::int32 var_18 = 2;
    wp::vec_t<6, wp::float32> var_19;
    //---------
    // forward
    // def _cfrc_subtree(                                                                     <L 1782>
    // worldid, bodyid = wp.tid()                                                             <L 1791>
    builtin_tid2d(var_0, var_1);
    // if bodyid == 0:  # summed from the tree roots in _cfrc_world                           <L 1792>
    var_3 = (var_1 == var_2);
    if (var_3) {
        // return                                                                             <L 1793>
        return;
    }
    // frc = cfrc_body_in[worldid, bodyid]                                                    <L 1795>
    var_4 = wp::address(var_cfrc_body_in, var_0, var_1);
    var_7 = wp::load(var_4, var_cfrc_body_in, var_6);
    var_5 = wp::copy(var_7);
    // for j in range(bodyid + 1, bodyid + body_subtreenum[bodyid]):                          <L 1796>
    var_9 = wp::add(var_1, var_8);
    var_10 = wp::address(var_body_subtreenum, var_1);
    var_13 = wp::load(var_10, var_body_subtreenum, var_12);
    var_11 = wp::add(var_1, var_13);
    var_14 = wp::range(var_9, var_11);
    start_for_1:;
        if (iter_cmp(var_14) == 0) goto end_for_1;
        var_15 = wp::iter_next(var_14);
        // frc += cfrc_body_in[worldid, j]                                                    <L 1797>
        var_16 = wp::address(var_cfrc_body_in, var_0, var_15);
        var_19 = wp::load(var_16, var_cfrc_body_in, var_18);
        var_17 = wp::add(var_5, var_19);
        wp::assign(var_5, var_17);
        goto start_for_1;
    end_for_1:;
    // cfrc_int_out[worldid, bodyid] = frc                                                    <L 1798>
    wp::array_store(var_cfrc_int_out, var_0, var_1, var_5);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cfrc_subtree_746339a4_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_subtree_746339a4 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cfrc_subtree_746339a4_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cfrc_subtree_746339a4_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cfrc_subtree_746339a4_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_subtree_746339a4 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cfrc_subtree_746339a4_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cfrc_subtree_746339a4_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_subtree_746339a4 *_wp_args)
{
    _cfrc_subtree_746339a4_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__flex_nodes_7c3ae771 {
    wp::int32 nflex;
    wp::array_t<wp::int32> flex_nodeadr;
    wp::array_t<wp::int32> flex_nodenum;
    wp::array_t<wp::int32> flex_nodebodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_node;
    wp::array_t<bool> flex_centered;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flexnode_xpos_out;
};


template <bool wp_linear_contiguous>
static void _flex_nodes_7c3ae771_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__flex_nodes_7c3ae771 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nflex = _wp_args->nflex;
    wp::array_t<wp::int32> var_flex_nodeadr = _wp_args->flex_nodeadr;
    wp::array_t<wp::int32> var_flex_nodenum = _wp_args->flex_nodenum;
    wp::array_t<wp::int32> var_flex_nodebodyid = _wp_args->flex_nodebodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_node = _wp_args->flex_node;
    wp::array_t<bool> var_flex_centered = _wp_args->flex_centered;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in = _wp_args->xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexnode_xpos_out = _wp_args->flexnode_xpos_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::range_t var_2;
    wp::int32 var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    bool var_8;
    const wp::int32 var_9 = 0;
    bool var_10;
    wp::int32* var_11;
    bool var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::int32* var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::vec_t<3, wp::float32>* var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    bool* var_23;
    const wp::int32 var_24 = 1;
    bool var_25;
    const wp::int32 var_26 = 1;
    bool var_27;
    const wp::int32 var_28 = 1;
    bool var_29;
    wp::vec_t<3, wp::float32>* var_30;
    wp::vec_t<3, wp::float32> var_31;
    const wp::int32 var_32 = 1;
    wp::vec_t<3, wp::float32> var_33;
    bool var_34;
    const wp::int32 var_35 = 0;
    wp::float32 var_36;
    const wp::float32 var_37 = 0.0;
    bool var_38;
    const wp::int32 var_39 = 1;
    wp::float32 var_40;
    const wp::float32 var_41 = 0.0;
    bool var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    const wp::float32 var_45 = 0.0;
    bool var_46;
    wp::mat_t<3, 3, wp::float32>* var_47;
    wp::mat_t<3, 3, wp::float32> var_48;
    const wp::int32 var_49 = 2;
    wp::mat_t<3, 3, wp::float32> var_50;
    wp::vec_t<3, wp::float32> var_51;
    wp::vec_t<3, wp::float32> var_52;
    const wp::int32 var_53 = 1;
    bool var_54;
    //---------
    // forward
    // def _flex_nodes(                                                                       <L 350>
    // worldid, nodeid = wp.tid()                                                             <L 364>
    builtin_tid2d(var_0, var_1);
    // for f in range(nflex):                                                                 <L 366>
    var_2 = wp::range(var_nflex);
    start_for_0:;
        if (iter_cmp(var_2) == 0) goto end_for_0;
        var_3 = wp::iter_next(var_2);
        // locid = nodeid - flex_nodeadr[f]                                                   <L 367>
        var_4 = wp::address(var_flex_nodeadr, var_3);
        var_7 = wp::load(var_4, var_flex_nodeadr, var_6);
        var_5 = wp::sub(var_1, var_7);
        // if locid >= 0 and locid < flex_nodenum[f]:                                         <L 368>
        var_10 = (var_5 >= var_9);
        var_8 = var_10;
        if (var_8) {
            var_11 = wp::address(var_flex_nodenum, var_3);
            var_14 = wp::load(var_11, var_flex_nodenum, var_13);
            var_12 = (var_5 < var_14);
            var_8 = var_8 && var_12;
        }
        if (var_8) {
            // break                                                                          <L 369>
            goto end_for_0;
        }
        goto start_for_0;
    end_for_0:;
    // bodyid = flex_nodebodyid[nodeid]                                                       <L 371>
    var_15 = wp::address(var_flex_nodebodyid, var_1);
    var_18 = wp::load(var_15, var_flex_nodebodyid, var_17);
    var_16 = wp::copy(var_18);
    // xpos = xpos_in[worldid, bodyid]                                                        <L 372>
    var_19 = wp::address(var_xpos_in, var_0, var_16);
    var_22 = wp::load(var_19, var_xpos_in, var_21);
    var_20 = wp::copy(var_22);
    // if flex_centered[f]:                                                                   <L 374>
    var_23 = wp::address(var_flex_centered, var_3);
    var_25 = wp::load(var_23, var_flex_centered, var_24);
    if (var_25) {
        // flexnode_xpos_out[worldid, nodeid] = xpos                                          <L 375>
        wp::array_store(var_flexnode_xpos_out, var_0, var_1, var_20);
    }
    var_27 = wp::load(var_23, var_flex_centered, var_26);
    var_29 = wp::load(var_23, var_flex_centered, var_28);
    if (!var_29) {
        // local_pos = flex_node[nodeid]                                                      <L 377>
        var_30 = wp::address(var_flex_node, var_1);
        var_33 = wp::load(var_30, var_flex_node, var_32);
        var_31 = wp::copy(var_33);
        // if local_pos[0] == 0.0 and local_pos[1] == 0.0 and local_pos[2] == 0.0:            <L 378>
        var_36 = wp::extract(var_31, var_35);
        var_38 = (var_36 == var_37);
        var_34 = var_38;
        if (var_34) {
            var_40 = wp::extract(var_31, var_39);
            var_42 = (var_40 == var_41);
            var_34 = var_34 && var_42;
        }
        if (var_34) {
            var_44 = wp::extract(var_31, var_43);
            var_46 = (var_44 == var_45);
            var_34 = var_34 && var_46;
        }
        if (var_34) {
            // flexnode_xpos_out[worldid, nodeid] = xpos                                      <L 379>
            wp::array_store(var_flexnode_xpos_out, var_0, var_1, var_20);
        }
        else {
            // xmat = xmat_in[worldid, bodyid]                                                <L 381>
            var_47 = wp::address(var_xmat_in, var_0, var_16);
            var_50 = wp::load(var_47, var_xmat_in, var_49);
            var_48 = wp::copy(var_50);
            // flexnode_xpos_out[worldid, nodeid] = xmat @ local_pos + xpos                   <L 382>
            var_51 = wp::mul(var_48, var_31);
            var_52 = wp::add(var_51, var_20);
            wp::array_store(var_flexnode_xpos_out, var_0, var_1, var_52);
        }
    }
    var_54 = wp::load(var_23, var_flex_centered, var_53);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _flex_nodes_7c3ae771_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_nodes_7c3ae771 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _flex_nodes_7c3ae771_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _flex_nodes_7c3ae771_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _flex_nodes_7c3ae771_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_nodes_7c3ae771 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _flex_nodes_7c3ae771_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _flex_nodes_7c3ae771_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_nodes_7c3ae771 *_wp_args)
{
    _flex_nodes_7c3ae771_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__crb_subtree_9577c376 {
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<10, wp::float32>> cinert_in;
    wp::array_t<wp::vec_t<10, wp::float32>> crb_out;
};


template <bool wp_linear_contiguous>
static void _crb_subtree_9577c376_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__crb_subtree_9577c376 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<10, wp::float32>> var_cinert_in = _wp_args->cinert_in;
    wp::array_t<wp::vec_t<10, wp::float32>> var_crb_out = _wp_args->crb_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::vec_t<10, wp::float32>* var_2;
    wp::vec_t<10, wp::float32> var_3;
    const wp::int32 var_4 = 2;
    wp::vec_t<10, wp::float32> var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::range_t var_14;
    wp::int32 var_15;
    wp::vec_t<10, wp::float32>* var_16;
    wp::vec_t<10, wp::float32> var_17;
    const wp::int32 var_18 = 2;
    wp::vec_t<10, wp::float32> var_19;
    //---------
    // forward
    // def _crb_subtree(                                                                      <L 1268>
    // worldid, bodyid = wp.tid()                                                             <L 1277>
    builtin_tid2d(var_0, var_1);
    // crb = cinert_in[worldid, bodyid]                                                       <L 1278>
    var_2 = wp::address(var_cinert_in, var_0, var_1);
    var_5 = wp::load(var_2, var_cinert_in, var_4);
    var_3 = wp::copy(var_5);
    // if bodyid != 0:  # crb does not accumulate into the world body                         <L 1279>
    var_7 = (var_1 != var_6);
    if (var_7) {
        // for j in range(bodyid + 1, bodyid + body_subtreenum[bodyid]):                      <L 1280>
        var_9 = wp::add(var_1, var_8);
        var_10 = wp::address(var_body_subtreenum, var_1);
        var_13 = wp::load(var_10, var_body_subtreenum, var_12);
        var_11 = wp::add(var_1, var_13);
        var_14 = wp::range(var_9, var_11);
        start_for_0:;
            if (iter_cmp(var_14) == 0) goto end_for_0;
            var_15 = wp::iter_next(var_14);
            // crb += cinert_in[worldid, j]                                                   <L 1281>
            var_16 = wp::address(var_cinert_in, var_0, var_15);
            var_19 = wp::load(var_16, var_cinert_in, var_18);
            var_17 = wp::add(var_3, var_19);
            wp::assign(var_3, var_17);
            goto start_for_0;
        end_for_0:;
    }
    // crb_out[worldid, bodyid] = crb                                                         <L 1282>
    wp::array_store(var_crb_out, var_0, var_1, var_3);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _crb_subtree_9577c376_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__crb_subtree_9577c376 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _crb_subtree_9577c376_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _crb_subtree_9577c376_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _crb_subtree_9577c376_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__crb_subtree_9577c376 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _crb_subtree_9577c376_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _crb_subtree_9577c376_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__crb_subtree_9577c376 *_wp_args)
{
    _crb_subtree_9577c376_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__kinematics_branch_95f8028e {
    wp::array_t<wp::float32> qpos0;
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::int32> body_mocapid;
    wp::array_t<wp::int32> body_jntnum;
    wp::array_t<wp::int32> body_jntadr;
    wp::array_t<wp::vec_t<3, wp::float32>> body_pos;
    wp::array_t<wp::quat_t<wp::float32>> body_quat;
    wp::array_t<wp::int32> jnt_type;
    wp::array_t<wp::int32> jnt_qposadr;
    wp::array_t<wp::vec_t<3, wp::float32>> jnt_pos;
    wp::array_t<wp::vec_t<3, wp::float32>> jnt_axis;
    wp::array_t<wp::int32> body_branches;
    wp::array_t<wp::int32> body_branch_start;
    wp::array_t<wp::float32> qpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> mocap_pos_in;
    wp::array_t<wp::quat_t<wp::float32>> mocap_quat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_out;
    wp::array_t<wp::quat_t<wp::float32>> xquat_out;
    wp::array_t<wp::vec_t<3, wp::float32>> xanchor_out;
    wp::array_t<wp::vec_t<3, wp::float32>> xaxis_out;
};


template <bool wp_linear_contiguous>
static void _kinematics_branch_95f8028e_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__kinematics_branch_95f8028e *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_qpos0 = _wp_args->qpos0;
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::int32> var_body_mocapid = _wp_args->body_mocapid;
    wp::array_t<wp::int32> var_body_jntnum = _wp_args->body_jntnum;
    wp::array_t<wp::int32> var_body_jntadr = _wp_args->body_jntadr;
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_pos = _wp_args->body_pos;
    wp::array_t<wp::quat_t<wp::float32>> var_body_quat = _wp_args->body_quat;
    wp::array_t<wp::int32> var_jnt_type = _wp_args->jnt_type;
    wp::array_t<wp::int32> var_jnt_qposadr = _wp_args->jnt_qposadr;
    wp::array_t<wp::vec_t<3, wp::float32>> var_jnt_pos = _wp_args->jnt_pos;
    wp::array_t<wp::vec_t<3, wp::float32>> var_jnt_axis = _wp_args->jnt_axis;
    wp::array_t<wp::int32> var_body_branches = _wp_args->body_branches;
    wp::array_t<wp::int32> var_body_branch_start = _wp_args->body_branch_start;
    wp::array_t<wp::float32> var_qpos_in = _wp_args->qpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_mocap_pos_in = _wp_args->mocap_pos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_mocap_quat_in = _wp_args->mocap_quat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_out = _wp_args->xpos_out;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_out = _wp_args->xquat_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xanchor_out = _wp_args->xanchor_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xaxis_out = _wp_args->xaxis_out;
    //---------
    // primal vars
    wp::int32 var_0;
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
    wp::array_t<wp::float32> var_12;
    wp::range_t var_13;
    wp::int32 var_14;
    wp::int32* var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::int32* var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    wp::int32* var_23;
    wp::int32 var_24;
    const wp::int32 var_25 = 1;
    wp::int32 var_26;
    wp::int32* var_27;
    wp::int32 var_28;
    const wp::int32 var_29 = 1;
    wp::int32 var_30;
    const wp::int32 var_31 = 1;
    bool var_32;
    wp::int32* var_33;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    const wp::int32 var_37 = 0;
    bool var_38;
    wp::int32* var_39;
    wp::int32 var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    wp::float32* var_43;
    const wp::int32 var_44 = 1;
    wp::int32 var_45;
    wp::float32* var_46;
    const wp::int32 var_47 = 2;
    wp::int32 var_48;
    wp::float32* var_49;
    wp::vec_t<3, wp::float32> var_50;
    const wp::int32 var_51 = 1;
    wp::float32 var_52;
    const wp::int32 var_53 = 1;
    wp::float32 var_54;
    const wp::int32 var_55 = 1;
    wp::float32 var_56;
    const wp::int32 var_57 = 3;
    wp::int32 var_58;
    wp::float32* var_59;
    const wp::int32 var_60 = 4;
    wp::int32 var_61;
    wp::float32* var_62;
    const wp::int32 var_63 = 5;
    wp::int32 var_64;
    wp::float32* var_65;
    const wp::int32 var_66 = 6;
    wp::int32 var_67;
    wp::float32* var_68;
    wp::quat_t<wp::float32> var_69;
    const wp::int32 var_70 = 1;
    wp::float32 var_71;
    const wp::int32 var_72 = 1;
    wp::float32 var_73;
    const wp::int32 var_74 = 1;
    wp::float32 var_75;
    const wp::int32 var_76 = 1;
    wp::float32 var_77;
    wp::quat_t<wp::float32> var_78;
    wp::shape_t* var_79;
    const wp::int32 var_80 = 0;
    wp::int32 var_81;
    wp::shape_t var_82;
    wp::int32 var_83;
    wp::vec_t<3, wp::float32>* var_84;
    wp::vec_t<3, wp::float32> var_85;
    const wp::int32 var_86 = 2;
    wp::vec_t<3, wp::float32> var_87;
    wp::shape_t* var_88;
    const wp::int32 var_89 = 0;
    wp::int32 var_90;
    wp::shape_t var_91;
    wp::int32 var_92;
    wp::int32* var_93;
    wp::int32 var_94;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    wp::int32* var_97;
    wp::int32 var_98;
    const wp::int32 var_99 = 1;
    wp::int32 var_100;
    const wp::int32 var_101 = 0;
    bool var_102;
    wp::vec_t<3, wp::float32>* var_103;
    wp::vec_t<3, wp::float32> var_104;
    const wp::int32 var_105 = 2;
    wp::vec_t<3, wp::float32> var_106;
    wp::quat_t<wp::float32>* var_107;
    wp::quat_t<wp::float32> var_108;
    const wp::int32 var_109 = 2;
    wp::quat_t<wp::float32> var_110;
    wp::shape_t* var_111;
    const wp::int32 var_112 = 0;
    wp::int32 var_113;
    wp::shape_t var_114;
    wp::int32 var_115;
    wp::vec_t<3, wp::float32>* var_116;
    wp::vec_t<3, wp::float32> var_117;
    const wp::int32 var_118 = 2;
    wp::vec_t<3, wp::float32> var_119;
    wp::shape_t* var_120;
    const wp::int32 var_121 = 0;
    wp::int32 var_122;
    wp::shape_t var_123;
    wp::int32 var_124;
    wp::quat_t<wp::float32>* var_125;
    wp::quat_t<wp::float32> var_126;
    const wp::int32 var_127 = 2;
    wp::quat_t<wp::float32> var_128;
    wp::vec_t<3, wp::float32> var_129;
    wp::quat_t<wp::float32> var_130;
    const wp::int32 var_131 = 0;
    bool var_132;
    wp::quat_t<wp::float32>* var_133;
    wp::vec_t<3, wp::float32> var_134;
    const wp::int32 var_135 = 2;
    wp::quat_t<wp::float32> var_136;
    wp::vec_t<3, wp::float32>* var_137;
    wp::vec_t<3, wp::float32> var_138;
    const wp::int32 var_139 = 2;
    wp::vec_t<3, wp::float32> var_140;
    wp::quat_t<wp::float32>* var_141;
    wp::quat_t<wp::float32> var_142;
    const wp::int32 var_143 = 2;
    wp::quat_t<wp::float32> var_144;
    wp::vec_t<3, wp::float32> var_145;
    wp::quat_t<wp::float32> var_146;
    wp::range_t var_147;
    wp::int32 var_148;
    wp::int32* var_149;
    wp::int32 var_150;
    const wp::int32 var_151 = 1;
    wp::int32 var_152;
    wp::int32* var_153;
    wp::int32 var_154;
    const wp::int32 var_155 = 1;
    wp::int32 var_156;
    wp::shape_t* var_157;
    const wp::int32 var_158 = 0;
    wp::int32 var_159;
    wp::shape_t var_160;
    wp::int32 var_161;
    wp::vec_t<3, wp::float32>* var_162;
    wp::vec_t<3, wp::float32> var_163;
    const wp::int32 var_164 = 2;
    wp::vec_t<3, wp::float32> var_165;
    wp::vec_t<3, wp::float32>* var_166;
    wp::vec_t<3, wp::float32> var_167;
    const wp::int32 var_168 = 2;
    wp::vec_t<3, wp::float32> var_169;
    wp::vec_t<3, wp::float32> var_170;
    wp::vec_t<3, wp::float32> var_171;
    const wp::int32 var_172 = 1;
    bool var_173;
    const wp::int32 var_174 = 0;
    wp::int32 var_175;
    wp::float32* var_176;
    const wp::int32 var_177 = 1;
    wp::int32 var_178;
    wp::float32* var_179;
    const wp::int32 var_180 = 2;
    wp::int32 var_181;
    wp::float32* var_182;
    const wp::int32 var_183 = 3;
    wp::int32 var_184;
    wp::float32* var_185;
    wp::quat_t<wp::float32> var_186;
    const wp::int32 var_187 = 1;
    wp::float32 var_188;
    const wp::int32 var_189 = 1;
    wp::float32 var_190;
    const wp::int32 var_191 = 1;
    wp::float32 var_192;
    const wp::int32 var_193 = 1;
    wp::float32 var_194;
    wp::quat_t<wp::float32> var_195;
    wp::quat_t<wp::float32> var_196;
    wp::vec_t<3, wp::float32>* var_197;
    wp::vec_t<3, wp::float32> var_198;
    const wp::int32 var_199 = 2;
    wp::vec_t<3, wp::float32> var_200;
    wp::vec_t<3, wp::float32> var_201;
    const wp::int32 var_202 = 2;
    bool var_203;
    wp::float32* var_204;
    wp::shape_t* var_205;
    const wp::int32 var_206 = 0;
    wp::int32 var_207;
    wp::shape_t var_208;
    wp::int32 var_209;
    wp::float32* var_210;
    wp::float32 var_211;
    const wp::int32 var_212 = 1;
    wp::float32 var_213;
    const wp::int32 var_214 = 2;
    wp::float32 var_215;
    wp::vec_t<3, wp::float32> var_216;
    wp::vec_t<3, wp::float32> var_217;
    const wp::int32 var_218 = 3;
    bool var_219;
    wp::shape_t* var_220;
    const wp::int32 var_221 = 0;
    wp::int32 var_222;
    wp::shape_t var_223;
    wp::int32 var_224;
    wp::float32* var_225;
    wp::float32 var_226;
    const wp::int32 var_227 = 2;
    wp::float32 var_228;
    wp::float32* var_229;
    wp::float32 var_230;
    const wp::int32 var_231 = 1;
    wp::float32 var_232;
    wp::quat_t<wp::float32> var_233;
    wp::quat_t<wp::float32> var_234;
    wp::vec_t<3, wp::float32>* var_235;
    wp::vec_t<3, wp::float32> var_236;
    const wp::int32 var_237 = 2;
    wp::vec_t<3, wp::float32> var_238;
    wp::vec_t<3, wp::float32> var_239;
    wp::vec_t<3, wp::float32> var_240;
    wp::quat_t<wp::float32> var_241;
    wp::vec_t<3, wp::float32> var_242;
    wp::quat_t<wp::float32> var_243;
    wp::vec_t<3, wp::float32> var_244;
    wp::quat_t<wp::float32> var_245;
    const wp::int32 var_246 = 1;
    wp::int32 var_247;
    wp::quat_t<wp::float32> var_248;
    //---------
    // forward
    // def _kinematics_branch(                                                                <L 55>
    // worldid, branchid = wp.tid()                                                           <L 80>
    builtin_tid2d(var_0, var_1);
    // start = body_branch_start[branchid]                                                    <L 82>
    var_2 = wp::address(var_body_branch_start, var_1);
    var_5 = wp::load(var_2, var_body_branch_start, var_4);
    var_3 = wp::copy(var_5);
    // end = body_branch_start[branchid + 1]                                                  <L 83>
    var_7 = wp::add(var_1, var_6);
    var_8 = wp::address(var_body_branch_start, var_7);
    var_11 = wp::load(var_8, var_body_branch_start, var_10);
    var_9 = wp::copy(var_11);
    // qpos = qpos_in[worldid]                                                                <L 85>
    var_12 = wp::view(var_qpos_in, var_0);
    // for i in range(start, end):                                                            <L 87>
    var_13 = wp::range(var_3, var_9);
    start_for_0:;
        if (iter_cmp(var_13) == 0) goto end_for_0;
        var_14 = wp::iter_next(var_13);
        // bodyid = body_branches[i]                                                          <L 88>
        var_15 = wp::address(var_body_branches, var_14);
        var_18 = wp::load(var_15, var_body_branches, var_17);
        var_16 = wp::copy(var_18);
        // pid = body_parentid[bodyid]                                                        <L 89>
        var_19 = wp::address(var_body_parentid, var_16);
        var_22 = wp::load(var_19, var_body_parentid, var_21);
        var_20 = wp::copy(var_22);
        // jntadr = body_jntadr[bodyid]                                                       <L 90>
        var_23 = wp::address(var_body_jntadr, var_16);
        var_26 = wp::load(var_23, var_body_jntadr, var_25);
        var_24 = wp::copy(var_26);
        // jntnum = body_jntnum[bodyid]                                                       <L 91>
        var_27 = wp::address(var_body_jntnum, var_16);
        var_30 = wp::load(var_27, var_body_jntnum, var_29);
        var_28 = wp::copy(var_30);
        // if jntnum == 1:                                                                    <L 93>
        var_32 = (var_28 == var_31);
        if (var_32) {
            // jnt_type_ = jnt_type[jntadr]                                                   <L 94>
            var_33 = wp::address(var_jnt_type, var_24);
            var_36 = wp::load(var_33, var_jnt_type, var_35);
            var_34 = wp::copy(var_36);
            // if jnt_type_ == JointType.FREE:                                                <L 95>
            var_38 = (var_34 == var_37);
            if (var_38) {
                // qadr = jnt_qposadr[jntadr]                                                 <L 96>
                var_39 = wp::address(var_jnt_qposadr, var_24);
                var_42 = wp::load(var_39, var_jnt_qposadr, var_41);
                var_40 = wp::copy(var_42);
                // xpos = wp.vec3(qpos[qadr], qpos[qadr + 1], qpos[qadr + 2])                 <L 97>
                var_43 = wp::address(var_12, var_40);
                var_45 = wp::add(var_40, var_44);
                var_46 = wp::address(var_12, var_45);
                var_48 = wp::add(var_40, var_47);
                var_49 = wp::address(var_12, var_48);
                var_52 = wp::load(var_43, var_12, var_51);
                var_54 = wp::load(var_46, var_12, var_53);
                var_56 = wp::load(var_49, var_12, var_55);
                var_50 = wp::vec_t<3, wp::float32>(var_52, var_54, var_56);
                // xquat = wp.quat(qpos[qadr + 3], qpos[qadr + 4], qpos[qadr + 5], qpos[qadr + 6])       <L 98>
                var_58 = wp::add(var_40, var_57);
                var_59 = wp::address(var_12, var_58);
                var_61 = wp::add(var_40, var_60);
                var_62 = wp::address(var_12, var_61);
                var_64 = wp::add(var_40, var_63);
                var_65 = wp::address(var_12, var_64);
                var_67 = wp::add(var_40, var_66);
                var_68 = wp::address(var_12, var_67);
                var_71 = wp::load(var_59, var_12, var_70);
                var_73 = wp::load(var_62, var_12, var_72);
                var_75 = wp::load(var_65, var_12, var_74);
                var_77 = wp::load(var_68, var_12, var_76);
                var_69 = wp::quat_t<wp::float32>(var_71, var_73, var_75, var_77);
                // xquat = wp.normalize(xquat)                                                <L 99>
                var_78 = wp::normalize(var_69);
                // xpos_out[worldid, bodyid] = xpos                                           <L 101>
                wp::array_store(var_xpos_out, var_0, var_16, var_50);
                // xquat_out[worldid, bodyid] = xquat                                         <L 102>
                wp::array_store(var_xquat_out, var_0, var_16, var_78);
                // xanchor_out[worldid, jntadr] = xpos                                        <L 103>
                wp::array_store(var_xanchor_out, var_0, var_24, var_50);
                // xaxis_out[worldid, jntadr] = jnt_axis[worldid % jnt_axis.shape[0], jntadr]       <L 104>
                var_79 = &(var_jnt_axis.shape);
                var_82 = wp::load(var_79);
                var_81 = wp::extract(var_82, var_80);
                var_83 = wp::mod(var_0, var_81);
                var_84 = wp::address(var_jnt_axis, var_83, var_24);
                var_87 = wp::load(var_84, var_jnt_axis, var_86);
                var_85 = wp::copy(var_87);
                wp::array_store(var_xaxis_out, var_0, var_24, var_85);
                // continue                                                                   <L 105>
                goto start_for_0;
            }
        }
        // jnt_pos_id = worldid % jnt_pos.shape[0]                                            <L 109>
        var_88 = &(var_jnt_pos.shape);
        var_91 = wp::load(var_88);
        var_90 = wp::extract(var_91, var_89);
        var_92 = wp::mod(var_0, var_90);
        // pid = body_parentid[bodyid]                                                        <L 110>
        var_93 = wp::address(var_body_parentid, var_16);
        var_96 = wp::load(var_93, var_body_parentid, var_95);
        var_94 = wp::copy(var_96);
        // mocapid = body_mocapid[bodyid]                                                     <L 113>
        var_97 = wp::address(var_body_mocapid, var_16);
        var_100 = wp::load(var_97, var_body_mocapid, var_99);
        var_98 = wp::copy(var_100);
        // if mocapid >= 0:                                                                   <L 114>
        var_102 = (var_98 >= var_101);
        if (var_102) {
            // xpos = mocap_pos_in[worldid, mocapid]                                          <L 115>
            var_103 = wp::address(var_mocap_pos_in, var_0, var_98);
            var_106 = wp::load(var_103, var_mocap_pos_in, var_105);
            var_104 = wp::copy(var_106);
            // xquat = mocap_quat_in[worldid, mocapid]                                        <L 116>
            var_107 = wp::address(var_mocap_quat_in, var_0, var_98);
            var_110 = wp::load(var_107, var_mocap_quat_in, var_109);
            var_108 = wp::copy(var_110);
        }
        else {
            // xpos = body_pos[worldid % body_pos.shape[0], bodyid]                           <L 118>
            var_111 = &(var_body_pos.shape);
            var_114 = wp::load(var_111);
            var_113 = wp::extract(var_114, var_112);
            var_115 = wp::mod(var_0, var_113);
            var_116 = wp::address(var_body_pos, var_115, var_16);
            var_119 = wp::load(var_116, var_body_pos, var_118);
            var_117 = wp::copy(var_119);
            // xquat = body_quat[worldid % body_quat.shape[0], bodyid]                        <L 119>
            var_120 = &(var_body_quat.shape);
            var_123 = wp::load(var_120);
            var_122 = wp::extract(var_123, var_121);
            var_124 = wp::mod(var_0, var_122);
            var_125 = wp::address(var_body_quat, var_124, var_16);
            var_128 = wp::load(var_125, var_body_quat, var_127);
            var_126 = wp::copy(var_128);
        }
        var_129 = wp::where(var_102, var_104, var_117);
        var_130 = wp::where(var_102, var_108, var_126);
        // if pid >= 0:                                                                       <L 121>
        var_132 = (var_94 >= var_131);
        if (var_132) {
            // xpos = math.rot_vec_quat(xpos, xquat_out[worldid, pid]) + xpos_out[worldid, pid]       <L 122>
            var_133 = wp::address(var_xquat_out, var_0, var_94);
            var_136 = wp::load(var_133, var_xquat_out, var_135);
            var_134 = rot_vec_quat_0(var_129, var_136);
            var_137 = wp::address(var_xpos_out, var_0, var_94);
            var_140 = wp::load(var_137, var_xpos_out, var_139);
            var_138 = wp::add(var_134, var_140);
            // xquat = math.mul_quat(xquat_out[worldid, pid], xquat)                          <L 123>
            var_141 = wp::address(var_xquat_out, var_0, var_94);
            var_144 = wp::load(var_141, var_xquat_out, var_143);
            var_142 = mul_quat_0(var_144, var_130);
        }
        var_145 = wp::where(var_132, var_138, var_129);
        var_146 = wp::where(var_132, var_142, var_130);
        // for _ in range(jntnum):                                                            <L 125>
        var_147 = wp::range(var_28);
        start_for_2:;
            if (iter_cmp(var_147) == 0) goto end_for_2;
            var_148 = wp::iter_next(var_147);
            // qadr = jnt_qposadr[jntadr]                                                     <L 126>
            var_149 = wp::address(var_jnt_qposadr, var_24);
            var_152 = wp::load(var_149, var_jnt_qposadr, var_151);
            var_150 = wp::copy(var_152);
            // jnt_type_ = jnt_type[jntadr]                                                   <L 127>
            var_153 = wp::address(var_jnt_type, var_24);
            var_156 = wp::load(var_153, var_jnt_type, var_155);
            var_154 = wp::copy(var_156);
            // jnt_axis_ = jnt_axis[worldid % jnt_axis.shape[0], jntadr]                      <L 128>
            var_157 = &(var_jnt_axis.shape);
            var_160 = wp::load(var_157);
            var_159 = wp::extract(var_160, var_158);
            var_161 = wp::mod(var_0, var_159);
            var_162 = wp::address(var_jnt_axis, var_161, var_24);
            var_165 = wp::load(var_162, var_jnt_axis, var_164);
            var_163 = wp::copy(var_165);
            // xanchor = math.rot_vec_quat(jnt_pos[jnt_pos_id, jntadr], xquat) + xpos         <L 129>
            var_166 = wp::address(var_jnt_pos, var_92, var_24);
            var_169 = wp::load(var_166, var_jnt_pos, var_168);
            var_167 = rot_vec_quat_0(var_169, var_146);
            var_170 = wp::add(var_167, var_145);
            // xaxis = math.rot_vec_quat(jnt_axis_, xquat)                                    <L 130>
            var_171 = rot_vec_quat_0(var_163, var_146);
            // if jnt_type_ == JointType.BALL:                                                <L 132>
            var_173 = (var_154 == var_172);
            if (var_173) {
                // qloc = wp.quat(qpos[qadr + 0], qpos[qadr + 1], qpos[qadr + 2], qpos[qadr + 3])       <L 133>
                var_175 = wp::add(var_150, var_174);
                var_176 = wp::address(var_12, var_175);
                var_178 = wp::add(var_150, var_177);
                var_179 = wp::address(var_12, var_178);
                var_181 = wp::add(var_150, var_180);
                var_182 = wp::address(var_12, var_181);
                var_184 = wp::add(var_150, var_183);
                var_185 = wp::address(var_12, var_184);
                var_188 = wp::load(var_176, var_12, var_187);
                var_190 = wp::load(var_179, var_12, var_189);
                var_192 = wp::load(var_182, var_12, var_191);
                var_194 = wp::load(var_185, var_12, var_193);
                var_186 = wp::quat_t<wp::float32>(var_188, var_190, var_192, var_194);
                // qloc = wp.normalize(qloc)                                                  <L 134>
                var_195 = wp::normalize(var_186);
                // xquat = math.mul_quat(xquat, qloc)                                         <L 135>
                var_196 = mul_quat_0(var_146, var_195);
                // xpos = xanchor - math.rot_vec_quat(jnt_pos[jnt_pos_id, jntadr], xquat)       <L 137>
                var_197 = wp::address(var_jnt_pos, var_92, var_24);
                var_200 = wp::load(var_197, var_jnt_pos, var_199);
                var_198 = rot_vec_quat_0(var_200, var_196);
                var_201 = wp::sub(var_170, var_198);
            }
            else {
                // elif jnt_type_ == JointType.SLIDE:                                         <L 138>
                var_203 = (var_154 == var_202);
                if (var_203) {
                    // xpos += xaxis * (qpos[qadr] - qpos0[worldid % qpos0.shape[0], qadr])       <L 139>
                    var_204 = wp::address(var_12, var_150);
                    var_205 = &(var_qpos0.shape);
                    var_208 = wp::load(var_205);
                    var_207 = wp::extract(var_208, var_206);
                    var_209 = wp::mod(var_0, var_207);
                    var_210 = wp::address(var_qpos0, var_209, var_150);
                    var_213 = wp::load(var_204, var_12, var_212);
                    var_215 = wp::load(var_210, var_qpos0, var_214);
                    var_211 = wp::sub(var_213, var_215);
                    var_216 = wp::mul(var_171, var_211);
                    var_217 = wp::add(var_145, var_216);
                }
                else {
                    // elif jnt_type_ == JointType.HINGE:                                     <L 140>
                    var_219 = (var_154 == var_218);
                    if (var_219) {
                        // qpos0_ = qpos0[worldid % qpos0.shape[0], qadr]                     <L 141>
                        var_220 = &(var_qpos0.shape);
                        var_223 = wp::load(var_220);
                        var_222 = wp::extract(var_223, var_221);
                        var_224 = wp::mod(var_0, var_222);
                        var_225 = wp::address(var_qpos0, var_224, var_150);
                        var_228 = wp::load(var_225, var_qpos0, var_227);
                        var_226 = wp::copy(var_228);
                        // qloc_ = math.axis_angle_to_quat(jnt_axis_, qpos[qadr] - qpos0_)       <L 142>
                        var_229 = wp::address(var_12, var_150);
                        var_232 = wp::load(var_229, var_12, var_231);
                        var_230 = wp::sub(var_232, var_226);
                        var_233 = axis_angle_to_quat_0(var_163, var_230);
                        // xquat = math.mul_quat(xquat, qloc_)                                <L 143>
                        var_234 = mul_quat_0(var_146, var_233);
                        // xpos = xanchor - math.rot_vec_quat(jnt_pos[jnt_pos_id, jntadr], xquat)       <L 145>
                        var_235 = wp::address(var_jnt_pos, var_92, var_24);
                        var_238 = wp::load(var_235, var_jnt_pos, var_237);
                        var_236 = rot_vec_quat_0(var_238, var_234);
                        var_239 = wp::sub(var_170, var_236);
                    }
                    var_240 = wp::where(var_219, var_239, var_145);
                    var_241 = wp::where(var_219, var_234, var_146);
                }
                var_242 = wp::where(var_203, var_217, var_240);
                var_243 = wp::where(var_203, var_146, var_241);
            }
            var_244 = wp::where(var_173, var_201, var_242);
            var_245 = wp::where(var_173, var_196, var_243);
            // xanchor_out[worldid, jntadr] = xanchor                                         <L 147>
            wp::array_store(var_xanchor_out, var_0, var_24, var_170);
            // xaxis_out[worldid, jntadr] = xaxis                                             <L 148>
            wp::array_store(var_xaxis_out, var_0, var_24, var_171);
            // jntadr += 1                                                                    <L 149>
            var_247 = wp::add(var_24, var_246);
            wp::assign(var_24, var_247);
            wp::assign(var_34, var_154);
            wp::assign(var_40, var_150);
            wp::assign(var_145, var_244);
            wp::assign(var_146, var_245);
            goto start_for_2;
        end_for_2:;
        // xquat = wp.normalize(xquat)                                                        <L 151>
        var_248 = wp::normalize(var_146);
        // xpos_out[worldid, bodyid] = xpos                                                   <L 152>
        wp::array_store(var_xpos_out, var_0, var_16, var_145);
        // xquat_out[worldid, bodyid] = xquat                                                 <L 153>
        wp::array_store(var_xquat_out, var_0, var_16, var_248);
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _kinematics_branch_95f8028e_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__kinematics_branch_95f8028e *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _kinematics_branch_95f8028e_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _kinematics_branch_95f8028e_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _kinematics_branch_95f8028e_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__kinematics_branch_95f8028e *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _kinematics_branch_95f8028e_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _kinematics_branch_95f8028e_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__kinematics_branch_95f8028e *_wp_args)
{
    _kinematics_branch_95f8028e_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__subtree_vel_forward_9b29aab7 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::float32> body_mass;
    wp::array_t<wp::vec_t<3, wp::float32>> body_inertia;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> ximat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> body_mom_out;
};


template <bool wp_linear_contiguous>
static void _subtree_vel_forward_9b29aab7_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__subtree_vel_forward_9b29aab7 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::float32> var_body_mass = _wp_args->body_mass;
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_inertia = _wp_args->body_inertia;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_ximat_in = _wp_args->ximat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_in = _wp_args->cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_body_mom_out = _wp_args->body_mom_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 0;
    wp::int32 var_4;
    wp::shape_t var_5;
    wp::int32 var_6;
    wp::shape_t* var_7;
    const wp::int32 var_8 = 0;
    wp::int32 var_9;
    wp::shape_t var_10;
    wp::int32 var_11;
    wp::vec_t<6, wp::float32>* var_12;
    wp::vec_t<6, wp::float32> var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<6, wp::float32> var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::vec_t<3, wp::float32> var_17;
    wp::vec_t<3, wp::float32>* var_18;
    wp::vec_t<3, wp::float32> var_19;
    const wp::int32 var_20 = 2;
    wp::vec_t<3, wp::float32> var_21;
    wp::mat_t<3, 3, wp::float32>* var_22;
    wp::mat_t<3, 3, wp::float32> var_23;
    const wp::int32 var_24 = 2;
    wp::mat_t<3, 3, wp::float32> var_25;
    wp::int32* var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    wp::vec_t<3, wp::float32>* var_29;
    wp::vec_t<3, wp::float32> var_30;
    const wp::int32 var_31 = 2;
    wp::vec_t<3, wp::float32> var_32;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<3, wp::float32> var_34;
    wp::vec_t<3, wp::float32> var_35;
    wp::mat_t<3, 3, wp::float32> var_36;
    wp::vec_t<3, wp::float32> var_37;
    const wp::int32 var_38 = 0;
    wp::float32 var_39;
    wp::vec_t<3, wp::float32>* var_40;
    const wp::int32 var_41 = 0;
    wp::float32 var_42;
    const wp::int32 var_43 = 2;
    wp::vec_t<3, wp::float32> var_44;
    wp::float32 var_45;
    const wp::int32 var_46 = 1;
    wp::float32 var_47;
    wp::vec_t<3, wp::float32>* var_48;
    const wp::int32 var_49 = 1;
    wp::float32 var_50;
    const wp::int32 var_51 = 2;
    wp::vec_t<3, wp::float32> var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 2;
    wp::float32 var_55;
    wp::vec_t<3, wp::float32>* var_56;
    const wp::int32 var_57 = 2;
    wp::float32 var_58;
    const wp::int32 var_59 = 2;
    wp::vec_t<3, wp::float32> var_60;
    wp::float32 var_61;
    wp::vec_t<3, wp::float32> var_62;
    wp::float32* var_63;
    wp::vec_t<3, wp::float32> var_64;
    const wp::int32 var_65 = 2;
    wp::float32 var_66;
    wp::vec_t<6, wp::float32> var_67;
    //---------
    // forward
    // def _subtree_vel_forward(                                                              <L 4516>
    // worldid, bodyid = wp.tid()                                                             <L 4530>
    builtin_tid2d(var_0, var_1);
    // body_mass_id = worldid % body_mass.shape[0]                                            <L 4531>
    var_2 = &(var_body_mass.shape);
    var_5 = wp::load(var_2);
    var_4 = wp::extract(var_5, var_3);
    var_6 = wp::mod(var_0, var_4);
    // body_inertia_id = worldid % body_inertia.shape[0]                                      <L 4532>
    var_7 = &(var_body_inertia.shape);
    var_10 = wp::load(var_7);
    var_9 = wp::extract(var_10, var_8);
    var_11 = wp::mod(var_0, var_9);
    // cvel = cvel_in[worldid, bodyid]                                                        <L 4534>
    var_12 = wp::address(var_cvel_in, var_0, var_1);
    var_15 = wp::load(var_12, var_cvel_in, var_14);
    var_13 = wp::copy(var_15);
    // ang = wp.spatial_top(cvel)                                                             <L 4535>
    var_16 = wp::spatial_top(var_13);
    // lin = wp.spatial_bottom(cvel)                                                          <L 4536>
    var_17 = wp::spatial_bottom(var_13);
    // xipos = xipos_in[worldid, bodyid]                                                      <L 4537>
    var_18 = wp::address(var_xipos_in, var_0, var_1);
    var_21 = wp::load(var_18, var_xipos_in, var_20);
    var_19 = wp::copy(var_21);
    // ximat = ximat_in[worldid, bodyid]                                                      <L 4538>
    var_22 = wp::address(var_ximat_in, var_0, var_1);
    var_25 = wp::load(var_22, var_ximat_in, var_24);
    var_23 = wp::copy(var_25);
    // subtree_com_root = subtree_com_in[worldid, body_rootid[bodyid]]                        <L 4539>
    var_26 = wp::address(var_body_rootid, var_1);
    var_28 = wp::load(var_26, var_body_rootid, var_27);
    var_29 = wp::address(var_subtree_com_in, var_0, var_28);
    var_32 = wp::load(var_29, var_subtree_com_in, var_31);
    var_30 = wp::copy(var_32);
    // lin -= wp.cross(xipos - subtree_com_root, ang)                                         <L 4541>
    var_33 = wp::sub(var_19, var_30);
    var_34 = wp::cross(var_33, var_16);
    var_35 = wp::sub(var_17, var_34);
    // dv = wp.transpose(ximat) @ ang                                                         <L 4543>
    var_36 = wp::transpose(var_23);
    var_37 = wp::mul(var_36, var_16);
    // dv[0] *= body_inertia[body_inertia_id, bodyid][0]                                      <L 4544>
    var_39 = wp::extract(var_37, var_38);
    var_40 = wp::address(var_body_inertia, var_11, var_1);
    var_44 = wp::load(var_40, var_body_inertia, var_43);
    var_42 = wp::extract(var_44, var_41);
    var_45 = wp::mul(var_39, var_42);
    wp::assign_inplace(var_37, var_38, var_45);
    // dv[1] *= body_inertia[body_inertia_id, bodyid][1]                                      <L 4545>
    var_47 = wp::extract(var_37, var_46);
    var_48 = wp::address(var_body_inertia, var_11, var_1);
    var_52 = wp::load(var_48, var_body_inertia, var_51);
    var_50 = wp::extract(var_52, var_49);
    var_53 = wp::mul(var_47, var_50);
    wp::assign_inplace(var_37, var_46, var_53);
    // dv[2] *= body_inertia[body_inertia_id, bodyid][2]                                      <L 4546>
    var_55 = wp::extract(var_37, var_54);
    var_56 = wp::address(var_body_inertia, var_11, var_1);
    var_60 = wp::load(var_56, var_body_inertia, var_59);
    var_58 = wp::extract(var_60, var_57);
    var_61 = wp::mul(var_55, var_58);
    wp::assign_inplace(var_37, var_54, var_61);
    // body_mom_out[worldid, bodyid] = wp.spatial_vector(ximat @ dv, body_mass[body_mass_id, bodyid] * lin)       <L 4547>
    var_62 = wp::mul(var_23, var_37);
    var_63 = wp::address(var_body_mass, var_6, var_1);
    var_66 = wp::load(var_63, var_body_mass, var_65);
    var_64 = wp::mul(var_66, var_35);
    var_67 = wp::vec_t<6, wp::float32>(var_62, var_64);
    wp::array_store(var_body_mom_out, var_0, var_1, var_67);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _subtree_vel_forward_9b29aab7_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_vel_forward_9b29aab7 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _subtree_vel_forward_9b29aab7_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _subtree_vel_forward_9b29aab7_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _subtree_vel_forward_9b29aab7_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_vel_forward_9b29aab7 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _subtree_vel_forward_9b29aab7_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _subtree_vel_forward_9b29aab7_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_vel_forward_9b29aab7 *_wp_args)
{
    _subtree_vel_forward_9b29aab7_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__compute_body_inertial_frames_d3bdd81a {
    wp::array_t<wp::vec_t<3, wp::float32>> body_ipos;
    wp::array_t<wp::quat_t<wp::float32>> body_iquat;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> ximat_out;
};


template <bool wp_linear_contiguous>
static void _compute_body_inertial_frames_d3bdd81a_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__compute_body_inertial_frames_d3bdd81a *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_ipos = _wp_args->body_ipos;
    wp::array_t<wp::quat_t<wp::float32>> var_body_iquat = _wp_args->body_iquat;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_out = _wp_args->xipos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_ximat_out = _wp_args->ximat_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::vec_t<3, wp::float32>* var_2;
    wp::vec_t<3, wp::float32> var_3;
    const wp::int32 var_4 = 2;
    wp::vec_t<3, wp::float32> var_5;
    wp::quat_t<wp::float32>* var_6;
    wp::quat_t<wp::float32> var_7;
    const wp::int32 var_8 = 2;
    wp::quat_t<wp::float32> var_9;
    wp::shape_t* var_10;
    const wp::int32 var_11 = 0;
    wp::int32 var_12;
    wp::shape_t var_13;
    wp::int32 var_14;
    wp::vec_t<3, wp::float32>* var_15;
    wp::vec_t<3, wp::float32> var_16;
    const wp::int32 var_17 = 2;
    wp::vec_t<3, wp::float32> var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::shape_t* var_20;
    const wp::int32 var_21 = 0;
    wp::int32 var_22;
    wp::shape_t var_23;
    wp::int32 var_24;
    wp::quat_t<wp::float32>* var_25;
    wp::quat_t<wp::float32> var_26;
    const wp::int32 var_27 = 2;
    wp::quat_t<wp::float32> var_28;
    wp::mat_t<3, 3, wp::float32> var_29;
    //---------
    // forward
    // def _compute_body_inertial_frames(                                                     <L 157>
    // worldid, bodyid = wp.tid()                                                             <L 168>
    builtin_tid2d(var_0, var_1);
    // xpos = xpos_in[worldid, bodyid]                                                        <L 169>
    var_2 = wp::address(var_xpos_in, var_0, var_1);
    var_5 = wp::load(var_2, var_xpos_in, var_4);
    var_3 = wp::copy(var_5);
    // xquat = xquat_in[worldid, bodyid]                                                      <L 170>
    var_6 = wp::address(var_xquat_in, var_0, var_1);
    var_9 = wp::load(var_6, var_xquat_in, var_8);
    var_7 = wp::copy(var_9);
    // xipos_out[worldid, bodyid] = xpos + math.rot_vec_quat(body_ipos[worldid % body_ipos.shape[0], bodyid], xquat)       <L 171>
    var_10 = &(var_body_ipos.shape);
    var_13 = wp::load(var_10);
    var_12 = wp::extract(var_13, var_11);
    var_14 = wp::mod(var_0, var_12);
    var_15 = wp::address(var_body_ipos, var_14, var_1);
    var_18 = wp::load(var_15, var_body_ipos, var_17);
    var_16 = rot_vec_quat_0(var_18, var_7);
    var_19 = wp::add(var_3, var_16);
    wp::array_store(var_xipos_out, var_0, var_1, var_19);
    // ximat_out[worldid, bodyid] = math.quat_to_mat(math.mul_quat(xquat, body_iquat[worldid % body_iquat.shape[0], bodyid]))       <L 172>
    var_20 = &(var_body_iquat.shape);
    var_23 = wp::load(var_20);
    var_22 = wp::extract(var_23, var_21);
    var_24 = wp::mod(var_0, var_22);
    var_25 = wp::address(var_body_iquat, var_24, var_1);
    var_28 = wp::load(var_25, var_body_iquat, var_27);
    var_26 = mul_quat_0(var_7, var_28);
    var_29 = quat_to_mat_0(var_26);
    wp::array_store(var_ximat_out, var_0, var_1, var_29);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _compute_body_inertial_frames_d3bdd81a_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__compute_body_inertial_frames_d3bdd81a *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _compute_body_inertial_frames_d3bdd81a_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _compute_body_inertial_frames_d3bdd81a_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _compute_body_inertial_frames_d3bdd81a_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__compute_body_inertial_frames_d3bdd81a *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _compute_body_inertial_frames_d3bdd81a_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _compute_body_inertial_frames_d3bdd81a_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__compute_body_inertial_frames_d3bdd81a *_wp_args)
{
    _compute_body_inertial_frames_d3bdd81a_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__transmission_body_moment_scale_e0bec4b0 {
    wp::array_t<wp::int32> actuator_trntype_body_adr;
    wp::array_t<wp::int32> moment_rowadr_in;
    wp::array_t<wp::int32> actuator_trntype_body_ncon_in;
    wp::array_t<wp::float32> actuator_moment_out;
};


template <bool wp_linear_contiguous>
static void _transmission_body_moment_scale_e0bec4b0_cpu_kernel_forward(
    wp::launch_bounds_t<3> dim,
    size_t task_index,
    wp_args__transmission_body_moment_scale_e0bec4b0 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_actuator_trntype_body_adr = _wp_args->actuator_trntype_body_adr;
    wp::array_t<wp::int32> var_moment_rowadr_in = _wp_args->moment_rowadr_in;
    wp::array_t<wp::int32> var_actuator_trntype_body_ncon_in = _wp_args->actuator_trntype_body_ncon_in;
    wp::array_t<wp::float32> var_actuator_moment_out = _wp_args->actuator_moment_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    const wp::int32 var_5 = 2;
    wp::int32 var_6;
    const wp::int32 var_7 = 0;
    bool var_8;
    wp::int32* var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    wp::int32* var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 2;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    //---------
    // forward
    // def _transmission_body_moment_scale(                                                   <L 3750>
    // worldid, trnbodyid, dofid = wp.tid()                                                   <L 3760>
    builtin_tid3d(var_0, var_1, var_2);
    // ncon = actuator_trntype_body_ncon_in[worldid, trnbodyid]                               <L 3762>
    var_3 = wp::address(var_actuator_trntype_body_ncon_in, var_0, var_1);
    var_6 = wp::load(var_3, var_actuator_trntype_body_ncon_in, var_5);
    var_4 = wp::copy(var_6);
    // if ncon > 0:                                                                           <L 3764>
    var_8 = (var_4 > var_7);
    if (var_8) {
        // actid = actuator_trntype_body_adr[trnbodyid]                                       <L 3765>
        var_9 = wp::address(var_actuator_trntype_body_adr, var_1);
        var_12 = wp::load(var_9, var_actuator_trntype_body_adr, var_11);
        var_10 = wp::copy(var_12);
        // rowadr = moment_rowadr_in[worldid, actid]                                          <L 3766>
        var_13 = wp::address(var_moment_rowadr_in, var_0, var_10);
        var_16 = wp::load(var_13, var_moment_rowadr_in, var_15);
        var_14 = wp::copy(var_16);
        // actuator_moment_out[worldid, rowadr + dofid] /= -float(ncon)                       <L 3767>
        var_17 = wp::add(var_14, var_2);
        var_18 = wp::address(var_actuator_moment_out, var_0, var_17);
        var_19 = wp::float(var_4);
        var_20 = wp::neg(var_19);
        var_22 = wp::load(var_18);
        var_21 = wp::div(var_22, var_20);
        wp::array_store(var_actuator_moment_out, var_0, var_17, var_21);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _transmission_body_moment_scale_e0bec4b0_cpu_forward_tasks(
    wp::launch_bounds_t<3> *dim,
    wp_args__transmission_body_moment_scale_e0bec4b0 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _transmission_body_moment_scale_e0bec4b0_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _transmission_body_moment_scale_e0bec4b0_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _transmission_body_moment_scale_e0bec4b0_cpu_forward_dispatch(
    wp::launch_bounds_t<3> *dim,
    wp_args__transmission_body_moment_scale_e0bec4b0 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _transmission_body_moment_scale_e0bec4b0_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _transmission_body_moment_scale_e0bec4b0_cpu_forward(
    wp::launch_bounds_t<3> *dim,
    wp_args__transmission_body_moment_scale_e0bec4b0 *_wp_args)
{
    _transmission_body_moment_scale_e0bec4b0_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__geom_local_to_global_e28b714c {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> body_weldid;
    wp::array_t<wp::int32> body_mocapid;
    wp::array_t<wp::int32> geom_bodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_pos;
    wp::array_t<wp::quat_t<wp::float32>> geom_quat;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_xpos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> geom_xmat_out;
};


template <bool wp_linear_contiguous>
static void _geom_local_to_global_e28b714c_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__geom_local_to_global_e28b714c *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_body_weldid = _wp_args->body_weldid;
    wp::array_t<wp::int32> var_body_mocapid = _wp_args->body_mocapid;
    wp::array_t<wp::int32> var_geom_bodyid = _wp_args->geom_bodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_pos = _wp_args->geom_pos;
    wp::array_t<wp::quat_t<wp::float32>> var_geom_quat = _wp_args->geom_quat;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_out = _wp_args->geom_xpos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_out = _wp_args->geom_xmat_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    bool var_6;
    wp::int32* var_7;
    const wp::int32 var_8 = 0;
    bool var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::int32* var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::int32* var_15;
    const wp::int32 var_16 = -1;
    bool var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::vec_t<3, wp::float32>* var_20;
    wp::vec_t<3, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::vec_t<3, wp::float32> var_23;
    wp::quat_t<wp::float32>* var_24;
    wp::quat_t<wp::float32> var_25;
    const wp::int32 var_26 = 2;
    wp::quat_t<wp::float32> var_27;
    wp::shape_t* var_28;
    const wp::int32 var_29 = 0;
    wp::int32 var_30;
    wp::shape_t var_31;
    wp::int32 var_32;
    wp::vec_t<3, wp::float32>* var_33;
    wp::vec_t<3, wp::float32> var_34;
    const wp::int32 var_35 = 2;
    wp::vec_t<3, wp::float32> var_36;
    wp::vec_t<3, wp::float32> var_37;
    wp::shape_t* var_38;
    const wp::int32 var_39 = 0;
    wp::int32 var_40;
    wp::shape_t var_41;
    wp::int32 var_42;
    wp::quat_t<wp::float32>* var_43;
    wp::quat_t<wp::float32> var_44;
    const wp::int32 var_45 = 2;
    wp::quat_t<wp::float32> var_46;
    wp::mat_t<3, 3, wp::float32> var_47;
    //---------
    // forward
    // def _geom_local_to_global(                                                             <L 187>
    // worldid, geomid = wp.tid()                                                             <L 202>
    builtin_tid2d(var_0, var_1);
    // bodyid = geom_bodyid[geomid]                                                           <L 203>
    var_2 = wp::address(var_geom_bodyid, var_1);
    var_5 = wp::load(var_2, var_geom_bodyid, var_4);
    var_3 = wp::copy(var_5);
    // if body_weldid[bodyid] == 0 and body_mocapid[body_rootid[bodyid]] == -1:               <L 205>
    var_7 = wp::address(var_body_weldid, var_3);
    var_11 = wp::load(var_7, var_body_weldid, var_10);
    var_9 = (var_11 == var_8);
    var_6 = var_9;
    if (var_6) {
        var_12 = wp::address(var_body_rootid, var_3);
        var_14 = wp::load(var_12, var_body_rootid, var_13);
        var_15 = wp::address(var_body_mocapid, var_14);
        var_19 = wp::load(var_15, var_body_mocapid, var_18);
        var_17 = (var_19 == var_16);
        var_6 = var_6 && var_17;
    }
    if (var_6) {
        // return                                                                             <L 208>
        return;
    }
    // xpos = xpos_in[worldid, bodyid]                                                        <L 210>
    var_20 = wp::address(var_xpos_in, var_0, var_3);
    var_23 = wp::load(var_20, var_xpos_in, var_22);
    var_21 = wp::copy(var_23);
    // xquat = xquat_in[worldid, bodyid]                                                      <L 211>
    var_24 = wp::address(var_xquat_in, var_0, var_3);
    var_27 = wp::load(var_24, var_xquat_in, var_26);
    var_25 = wp::copy(var_27);
    // geom_xpos_out[worldid, geomid] = xpos + math.rot_vec_quat(geom_pos[worldid % geom_pos.shape[0], geomid], xquat)       <L 212>
    var_28 = &(var_geom_pos.shape);
    var_31 = wp::load(var_28);
    var_30 = wp::extract(var_31, var_29);
    var_32 = wp::mod(var_0, var_30);
    var_33 = wp::address(var_geom_pos, var_32, var_1);
    var_36 = wp::load(var_33, var_geom_pos, var_35);
    var_34 = rot_vec_quat_0(var_36, var_25);
    var_37 = wp::add(var_21, var_34);
    wp::array_store(var_geom_xpos_out, var_0, var_1, var_37);
    // geom_xmat_out[worldid, geomid] = math.quat_to_mat(math.mul_quat(xquat, geom_quat[worldid % geom_quat.shape[0], geomid]))       <L 213>
    var_38 = &(var_geom_quat.shape);
    var_41 = wp::load(var_38);
    var_40 = wp::extract(var_41, var_39);
    var_42 = wp::mod(var_0, var_40);
    var_43 = wp::address(var_geom_quat, var_42, var_1);
    var_46 = wp::load(var_43, var_geom_quat, var_45);
    var_44 = mul_quat_0(var_25, var_46);
    var_47 = quat_to_mat_0(var_44);
    wp::array_store(var_geom_xmat_out, var_0, var_1, var_47);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _geom_local_to_global_e28b714c_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__geom_local_to_global_e28b714c *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _geom_local_to_global_e28b714c_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _geom_local_to_global_e28b714c_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _geom_local_to_global_e28b714c_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__geom_local_to_global_e28b714c *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _geom_local_to_global_e28b714c_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _geom_local_to_global_e28b714c_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__geom_local_to_global_e28b714c *_wp_args)
{
    _geom_local_to_global_e28b714c_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__subtree_com_e3b624e7 {
    wp::array_t<wp::float32> body_mass;
    wp::array_t<wp::float32> body_subtreemass;
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_out;
};


template <bool wp_linear_contiguous>
static void _subtree_com_e3b624e7_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__subtree_com_e3b624e7 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_body_mass = _wp_args->body_mass;
    wp::array_t<wp::float32> var_body_subtreemass = _wp_args->body_subtreemass;
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_out = _wp_args->subtree_com_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::shape_t* var_4;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    wp::shape_t var_7;
    wp::int32 var_8;
    const wp::float32 var_9 = 0.0;
    wp::vec_t<3, wp::float32> var_10;
    wp::int32* var_11;
    wp::int32 var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::range_t var_15;
    wp::int32 var_16;
    wp::vec_t<3, wp::float32>* var_17;
    wp::float32* var_18;
    wp::vec_t<3, wp::float32> var_19;
    const wp::int32 var_20 = 2;
    wp::vec_t<3, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::float32 var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::shape_t* var_25;
    const wp::int32 var_26 = 0;
    wp::int32 var_27;
    wp::shape_t var_28;
    wp::int32 var_29;
    wp::float32* var_30;
    wp::float32 var_31;
    const wp::int32 var_32 = 2;
    wp::float32 var_33;
    const wp::float32 var_34 = 1e-15;
    bool var_35;
    wp::vec_t<3, wp::float32>* var_36;
    wp::vec_t<3, wp::float32> var_37;
    const wp::int32 var_38 = 2;
    wp::vec_t<3, wp::float32> var_39;
    wp::vec_t<3, wp::float32> var_40;
    wp::vec_t<3, wp::float32> var_41;
    //---------
    // forward
    // def _subtree_com(                                                                      <L 910>
    // worldid, bodyid = wp.tid()                                                             <L 921>
    builtin_tid2d(var_0, var_1);
    // if bodyid == 0:  # summed from the tree roots in _subtree_com_world                    <L 922>
    var_3 = (var_1 == var_2);
    if (var_3) {
        // return                                                                             <L 923>
        return;
    }
    // mass_id = worldid % body_mass.shape[0]                                                 <L 924>
    var_4 = &(var_body_mass.shape);
    var_7 = wp::load(var_4);
    var_6 = wp::extract(var_7, var_5);
    var_8 = wp::mod(var_0, var_6);
    // com = wp.vec3(0.0)                                                                     <L 926>
    var_10 = wp::vec_t<3, wp::float32>(var_9);
    // for j in range(bodyid, bodyid + body_subtreenum[bodyid]):                              <L 927>
    var_11 = wp::address(var_body_subtreenum, var_1);
    var_14 = wp::load(var_11, var_body_subtreenum, var_13);
    var_12 = wp::add(var_1, var_14);
    var_15 = wp::range(var_1, var_12);
    start_for_1:;
        if (iter_cmp(var_15) == 0) goto end_for_1;
        var_16 = wp::iter_next(var_15);
        // com += xipos_in[worldid, j] * body_mass[mass_id, j]                                <L 928>
        var_17 = wp::address(var_xipos_in, var_0, var_16);
        var_18 = wp::address(var_body_mass, var_8, var_16);
        var_21 = wp::load(var_17, var_xipos_in, var_20);
        var_23 = wp::load(var_18, var_body_mass, var_22);
        var_19 = wp::mul(var_21, var_23);
        var_24 = wp::add(var_10, var_19);
        wp::assign(var_10, var_24);
        goto start_for_1;
    end_for_1:;
    // mass = body_subtreemass[worldid % body_subtreemass.shape[0], bodyid]                   <L 930>
    var_25 = &(var_body_subtreemass.shape);
    var_28 = wp::load(var_25);
    var_27 = wp::extract(var_28, var_26);
    var_29 = wp::mod(var_0, var_27);
    var_30 = wp::address(var_body_subtreemass, var_29, var_1);
    var_33 = wp::load(var_30, var_body_subtreemass, var_32);
    var_31 = wp::copy(var_33);
    // if mass < MJ_MINVAL:                                                                   <L 932>
    var_35 = (var_31 < var_34);
    if (var_35) {
        // com = xipos_in[worldid, bodyid]                                                    <L 933>
        var_36 = wp::address(var_xipos_in, var_0, var_1);
        var_39 = wp::load(var_36, var_xipos_in, var_38);
        var_37 = wp::copy(var_39);
    }
    else {
        // com /= mass                                                                        <L 935>
        var_40 = wp::div(var_10, var_31);
    }
    var_41 = wp::where(var_35, var_37, var_40);
    // subtree_com_out[worldid, bodyid] = com                                                 <L 936>
    wp::array_store(var_subtree_com_out, var_0, var_1, var_41);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _subtree_com_e3b624e7_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_com_e3b624e7 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _subtree_com_e3b624e7_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _subtree_com_e3b624e7_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _subtree_com_e3b624e7_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_com_e3b624e7 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _subtree_com_e3b624e7_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _subtree_com_e3b624e7_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__subtree_com_e3b624e7 *_wp_args)
{
    _subtree_com_e3b624e7_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cinert_e79ce821 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::float32> body_mass;
    wp::array_t<wp::vec_t<3, wp::float32>> body_inertia;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> ximat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<10, wp::float32>> cinert_out;
};


template <bool wp_linear_contiguous>
static void _cinert_e79ce821_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cinert_e79ce821 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::float32> var_body_mass = _wp_args->body_mass;
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_inertia = _wp_args->body_inertia;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_ximat_in = _wp_args->ximat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<10, wp::float32>> var_cinert_out = _wp_args->cinert_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::mat_t<3, 3, wp::float32>* var_2;
    wp::mat_t<3, 3, wp::float32> var_3;
    const wp::int32 var_4 = 2;
    wp::mat_t<3, 3, wp::float32> var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 0;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::int32 var_10;
    wp::vec_t<3, wp::float32>* var_11;
    wp::vec_t<3, wp::float32> var_12;
    const wp::int32 var_13 = 2;
    wp::vec_t<3, wp::float32> var_14;
    wp::shape_t* var_15;
    const wp::int32 var_16 = 0;
    wp::int32 var_17;
    wp::shape_t var_18;
    wp::int32 var_19;
    wp::float32* var_20;
    wp::float32 var_21;
    const wp::int32 var_22 = 2;
    wp::float32 var_23;
    wp::vec_t<3, wp::float32>* var_24;
    wp::int32* var_25;
    const wp::int32 var_26 = 1;
    wp::int32 var_27;
    wp::vec_t<3, wp::float32>* var_28;
    wp::vec_t<3, wp::float32> var_29;
    const wp::int32 var_30 = 2;
    wp::vec_t<3, wp::float32> var_31;
    const wp::int32 var_32 = 2;
    wp::vec_t<3, wp::float32> var_33;
    wp::vec_t<10, wp::float32> var_34;
    const wp::int32 var_35 = 0;
    wp::vec_t<3, wp::float32> var_36;
    wp::vec_t<3, wp::float32> var_37;
    const wp::int32 var_38 = 1;
    wp::vec_t<3, wp::float32> var_39;
    wp::vec_t<3, wp::float32> var_40;
    const wp::int32 var_41 = 2;
    wp::vec_t<3, wp::float32> var_42;
    wp::vec_t<3, wp::float32> var_43;
    const wp::int32 var_44 = 0;
    wp::vec_t<3, wp::float32> var_45;
    wp::float32 var_46;
    const wp::int32 var_47 = 0;
    const wp::int32 var_48 = 1;
    wp::vec_t<3, wp::float32> var_49;
    wp::float32 var_50;
    const wp::int32 var_51 = 1;
    const wp::int32 var_52 = 2;
    wp::vec_t<3, wp::float32> var_53;
    wp::float32 var_54;
    const wp::int32 var_55 = 2;
    const wp::int32 var_56 = 1;
    wp::vec_t<3, wp::float32> var_57;
    wp::float32 var_58;
    const wp::int32 var_59 = 3;
    const wp::int32 var_60 = 2;
    wp::vec_t<3, wp::float32> var_61;
    wp::float32 var_62;
    const wp::int32 var_63 = 4;
    const wp::int32 var_64 = 2;
    wp::vec_t<3, wp::float32> var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 5;
    const wp::int32 var_68 = 0;
    const wp::int32 var_69 = 1;
    wp::float32 var_70;
    const wp::int32 var_71 = 1;
    wp::float32 var_72;
    wp::float32 var_73;
    const wp::int32 var_74 = 2;
    wp::float32 var_75;
    const wp::int32 var_76 = 2;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 1;
    const wp::int32 var_82 = 0;
    wp::float32 var_83;
    const wp::int32 var_84 = 0;
    wp::float32 var_85;
    wp::float32 var_86;
    const wp::int32 var_87 = 2;
    wp::float32 var_88;
    const wp::int32 var_89 = 2;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float32 var_92;
    wp::float32 var_93;
    const wp::int32 var_94 = 2;
    const wp::int32 var_95 = 0;
    wp::float32 var_96;
    const wp::int32 var_97 = 0;
    wp::float32 var_98;
    wp::float32 var_99;
    const wp::int32 var_100 = 1;
    wp::float32 var_101;
    const wp::int32 var_102 = 1;
    wp::float32 var_103;
    wp::float32 var_104;
    wp::float32 var_105;
    wp::float32 var_106;
    const wp::int32 var_107 = 3;
    const wp::int32 var_108 = 0;
    wp::float32 var_109;
    wp::float32 var_110;
    const wp::int32 var_111 = 1;
    wp::float32 var_112;
    wp::float32 var_113;
    const wp::int32 var_114 = 4;
    const wp::int32 var_115 = 0;
    wp::float32 var_116;
    wp::float32 var_117;
    const wp::int32 var_118 = 2;
    wp::float32 var_119;
    wp::float32 var_120;
    const wp::int32 var_121 = 5;
    const wp::int32 var_122 = 1;
    wp::float32 var_123;
    wp::float32 var_124;
    const wp::int32 var_125 = 2;
    wp::float32 var_126;
    wp::float32 var_127;
    const wp::int32 var_128 = 0;
    wp::float32 var_129;
    wp::float32 var_130;
    const wp::int32 var_131 = 6;
    const wp::int32 var_132 = 1;
    wp::float32 var_133;
    wp::float32 var_134;
    const wp::int32 var_135 = 7;
    const wp::int32 var_136 = 2;
    wp::float32 var_137;
    wp::float32 var_138;
    const wp::int32 var_139 = 8;
    const wp::int32 var_140 = 9;
    //---------
    // forward
    // def _cinert(                                                                           <L 970>
    // worldid, bodyid = wp.tid()                                                             <L 982>
    builtin_tid2d(var_0, var_1);
    // mat = ximat_in[worldid, bodyid]                                                        <L 983>
    var_2 = wp::address(var_ximat_in, var_0, var_1);
    var_5 = wp::load(var_2, var_ximat_in, var_4);
    var_3 = wp::copy(var_5);
    // inert = body_inertia[worldid % body_inertia.shape[0], bodyid]                          <L 984>
    var_6 = &(var_body_inertia.shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    var_10 = wp::mod(var_0, var_8);
    var_11 = wp::address(var_body_inertia, var_10, var_1);
    var_14 = wp::load(var_11, var_body_inertia, var_13);
    var_12 = wp::copy(var_14);
    // mass = body_mass[worldid % body_mass.shape[0], bodyid]                                 <L 985>
    var_15 = &(var_body_mass.shape);
    var_18 = wp::load(var_15);
    var_17 = wp::extract(var_18, var_16);
    var_19 = wp::mod(var_0, var_17);
    var_20 = wp::address(var_body_mass, var_19, var_1);
    var_23 = wp::load(var_20, var_body_mass, var_22);
    var_21 = wp::copy(var_23);
    // dif = xipos_in[worldid, bodyid] - subtree_com_in[worldid, body_rootid[bodyid]]         <L 986>
    var_24 = wp::address(var_xipos_in, var_0, var_1);
    var_25 = wp::address(var_body_rootid, var_1);
    var_27 = wp::load(var_25, var_body_rootid, var_26);
    var_28 = wp::address(var_subtree_com_in, var_0, var_27);
    var_31 = wp::load(var_24, var_xipos_in, var_30);
    var_33 = wp::load(var_28, var_subtree_com_in, var_32);
    var_29 = wp::sub(var_31, var_33);
    // res = vec10()                                                                          <L 989>
    var_34 = wp::vec_t<10, wp::float32>();
    // row0 = wp.cw_mul(mat[0], inert)                                                        <L 991>
    var_36 = wp::extract(var_3, var_35);
    var_37 = wp::cw_mul(var_36, var_12);
    // row1 = wp.cw_mul(mat[1], inert)                                                        <L 992>
    var_39 = wp::extract(var_3, var_38);
    var_40 = wp::cw_mul(var_39, var_12);
    // row2 = wp.cw_mul(mat[2], inert)                                                        <L 993>
    var_42 = wp::extract(var_3, var_41);
    var_43 = wp::cw_mul(var_42, var_12);
    // res[0] = wp.dot(row0, mat[0])                                                          <L 994>
    var_45 = wp::extract(var_3, var_44);
    var_46 = wp::dot(var_37, var_45);
    wp::assign_inplace(var_34, var_47, var_46);
    // res[1] = wp.dot(row1, mat[1])                                                          <L 995>
    var_49 = wp::extract(var_3, var_48);
    var_50 = wp::dot(var_40, var_49);
    wp::assign_inplace(var_34, var_51, var_50);
    // res[2] = wp.dot(row2, mat[2])                                                          <L 996>
    var_53 = wp::extract(var_3, var_52);
    var_54 = wp::dot(var_43, var_53);
    wp::assign_inplace(var_34, var_55, var_54);
    // res[3] = wp.dot(row0, mat[1])                                                          <L 997>
    var_57 = wp::extract(var_3, var_56);
    var_58 = wp::dot(var_37, var_57);
    wp::assign_inplace(var_34, var_59, var_58);
    // res[4] = wp.dot(row0, mat[2])                                                          <L 998>
    var_61 = wp::extract(var_3, var_60);
    var_62 = wp::dot(var_37, var_61);
    wp::assign_inplace(var_34, var_63, var_62);
    // res[5] = wp.dot(row1, mat[2])                                                          <L 999>
    var_65 = wp::extract(var_3, var_64);
    var_66 = wp::dot(var_40, var_65);
    wp::assign_inplace(var_34, var_67, var_66);
    // res[0] += mass * (dif[1] * dif[1] + dif[2] * dif[2])                                   <L 1001>
    var_70 = wp::extract(var_29, var_69);
    var_72 = wp::extract(var_29, var_71);
    var_73 = wp::mul(var_70, var_72);
    var_75 = wp::extract(var_29, var_74);
    var_77 = wp::extract(var_29, var_76);
    var_78 = wp::mul(var_75, var_77);
    var_79 = wp::add(var_73, var_78);
    var_80 = wp::mul(var_21, var_79);
    wp::add_inplace(var_34, var_68, var_80);
    // res[1] += mass * (dif[0] * dif[0] + dif[2] * dif[2])                                   <L 1002>
    var_83 = wp::extract(var_29, var_82);
    var_85 = wp::extract(var_29, var_84);
    var_86 = wp::mul(var_83, var_85);
    var_88 = wp::extract(var_29, var_87);
    var_90 = wp::extract(var_29, var_89);
    var_91 = wp::mul(var_88, var_90);
    var_92 = wp::add(var_86, var_91);
    var_93 = wp::mul(var_21, var_92);
    wp::add_inplace(var_34, var_81, var_93);
    // res[2] += mass * (dif[0] * dif[0] + dif[1] * dif[1])                                   <L 1003>
    var_96 = wp::extract(var_29, var_95);
    var_98 = wp::extract(var_29, var_97);
    var_99 = wp::mul(var_96, var_98);
    var_101 = wp::extract(var_29, var_100);
    var_103 = wp::extract(var_29, var_102);
    var_104 = wp::mul(var_101, var_103);
    var_105 = wp::add(var_99, var_104);
    var_106 = wp::mul(var_21, var_105);
    wp::add_inplace(var_34, var_94, var_106);
    // res[3] -= mass * dif[0] * dif[1]                                                       <L 1004>
    var_109 = wp::extract(var_29, var_108);
    var_110 = wp::mul(var_21, var_109);
    var_112 = wp::extract(var_29, var_111);
    var_113 = wp::mul(var_110, var_112);
    wp::sub_inplace(var_34, var_107, var_113);
    // res[4] -= mass * dif[0] * dif[2]                                                       <L 1005>
    var_116 = wp::extract(var_29, var_115);
    var_117 = wp::mul(var_21, var_116);
    var_119 = wp::extract(var_29, var_118);
    var_120 = wp::mul(var_117, var_119);
    wp::sub_inplace(var_34, var_114, var_120);
    // res[5] -= mass * dif[1] * dif[2]                                                       <L 1006>
    var_123 = wp::extract(var_29, var_122);
    var_124 = wp::mul(var_21, var_123);
    var_126 = wp::extract(var_29, var_125);
    var_127 = wp::mul(var_124, var_126);
    wp::sub_inplace(var_34, var_121, var_127);
    // res[6] = mass * dif[0]                                                                 <L 1008>
    var_129 = wp::extract(var_29, var_128);
    var_130 = wp::mul(var_21, var_129);
    wp::assign_inplace(var_34, var_131, var_130);
    // res[7] = mass * dif[1]                                                                 <L 1009>
    var_133 = wp::extract(var_29, var_132);
    var_134 = wp::mul(var_21, var_133);
    wp::assign_inplace(var_34, var_135, var_134);
    // res[8] = mass * dif[2]                                                                 <L 1010>
    var_137 = wp::extract(var_29, var_136);
    var_138 = wp::mul(var_21, var_137);
    wp::assign_inplace(var_34, var_139, var_138);
    // res[9] = mass                                                                          <L 1012>
    wp::assign_inplace(var_34, var_140, var_21);
    // cinert_out[worldid, bodyid] = res                                                      <L 1014>
    wp::array_store(var_cinert_out, var_0, var_1, var_34);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cinert_e79ce821_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cinert_e79ce821 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cinert_e79ce821_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cinert_e79ce821_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cinert_e79ce821_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cinert_e79ce821 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cinert_e79ce821_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cinert_e79ce821_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cinert_e79ce821 *_wp_args)
{
    _cinert_e79ce821_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__tendon_dot_ecb499a6 {
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> body_dofnum;
    wp::array_t<wp::int32> body_dofadr;
    wp::array_t<wp::int32> jnt_type;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::int32> dof_jntid;
    wp::array_t<wp::int32> site_bodyid;
    wp::array_t<wp::int32> tendon_type;
    wp::array_t<wp::int32> tendon_adr;
    wp::array_t<wp::int32> tendon_num;
    wp::array_t<wp::int32> tendon_actuatorid;
    wp::array_t<wp::int32> ten_J_rownnz;
    wp::array_t<wp::int32> ten_J_rowadr;
    wp::array_t<wp::int32> ten_J_colind;
    wp::array_t<wp::float32> tendon_armature;
    wp::array_t<wp::int32> wrap_type;
    wp::array_t<wp::int32> wrap_objid;
    wp::array_t<wp::float32> wrap_prm;
    wp::array_t<wp::int32> actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> actuator_trnid;
    wp::array_t<wp::float32> actuator_armature;
    wp::array_t<wp::vec_t<6, wp::float32>> actuator_gear;
    wp::array_t<wp::vec_t<3, wp::float32>> site_xpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_dot_in;
    wp::array_t<wp::float32> ten_Jdot_out;
};


template <bool wp_linear_contiguous>
static void _tendon_dot_ecb499a6_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__tendon_dot_ecb499a6 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_body_dofnum = _wp_args->body_dofnum;
    wp::array_t<wp::int32> var_body_dofadr = _wp_args->body_dofadr;
    wp::array_t<wp::int32> var_jnt_type = _wp_args->jnt_type;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::int32> var_dof_jntid = _wp_args->dof_jntid;
    wp::array_t<wp::int32> var_site_bodyid = _wp_args->site_bodyid;
    wp::array_t<wp::int32> var_tendon_type = _wp_args->tendon_type;
    wp::array_t<wp::int32> var_tendon_adr = _wp_args->tendon_adr;
    wp::array_t<wp::int32> var_tendon_num = _wp_args->tendon_num;
    wp::array_t<wp::int32> var_tendon_actuatorid = _wp_args->tendon_actuatorid;
    wp::array_t<wp::int32> var_ten_J_rownnz = _wp_args->ten_J_rownnz;
    wp::array_t<wp::int32> var_ten_J_rowadr = _wp_args->ten_J_rowadr;
    wp::array_t<wp::int32> var_ten_J_colind = _wp_args->ten_J_colind;
    wp::array_t<wp::float32> var_tendon_armature = _wp_args->tendon_armature;
    wp::array_t<wp::int32> var_wrap_type = _wp_args->wrap_type;
    wp::array_t<wp::int32> var_wrap_objid = _wp_args->wrap_objid;
    wp::array_t<wp::float32> var_wrap_prm = _wp_args->wrap_prm;
    wp::array_t<wp::int32> var_actuator_trntype = _wp_args->actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid = _wp_args->actuator_trnid;
    wp::array_t<wp::float32> var_actuator_armature = _wp_args->actuator_armature;
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear = _wp_args->actuator_gear;
    wp::array_t<wp::vec_t<3, wp::float32>> var_site_xpos_in = _wp_args->site_xpos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_in = _wp_args->cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_dot_in = _wp_args->cdof_dot_in;
    wp::array_t<wp::float32> var_ten_Jdot_out = _wp_args->ten_Jdot_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::float32 var_2;
    const wp::float32 var_3 = 0.0;
    bool var_4;
    wp::int32* var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    const wp::float32 var_14 = 1.0;
    wp::float32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    const wp::int32 var_20 = 0;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    bool var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 0;
    wp::int32 var_27;
    wp::int32* var_28;
    wp::int32 var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::int32 var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::int32* var_35;
    wp::int32 var_36;
    const wp::int32 var_37 = 1;
    wp::int32 var_38;
    wp::int32 var_39;
    const wp::int32 var_40 = 0;
    wp::int32 var_41;
    wp::int32* var_42;
    wp::int32 var_43;
    const wp::int32 var_44 = 1;
    wp::int32 var_45;
    wp::int32 var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    wp::int32* var_49;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    const wp::int32 var_53 = 2;
    bool var_54;
    bool var_55;
    bool var_56;
    bool var_57;
    wp::int32 var_58;
    wp::float32* var_59;
    wp::float32 var_60;
    const wp::int32 var_61 = 1;
    wp::float32 var_62;
    wp::float32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    wp::vec_t<3, wp::float32>* var_66;
    wp::vec_t<3, wp::float32> var_67;
    const wp::int32 var_68 = 2;
    wp::vec_t<3, wp::float32> var_69;
    wp::int32* var_70;
    wp::int32 var_71;
    const wp::int32 var_72 = 1;
    wp::int32 var_73;
    wp::vec_t<6, wp::float32>* var_74;
    wp::vec_t<6, wp::float32> var_75;
    const wp::int32 var_76 = 2;
    wp::vec_t<6, wp::float32> var_77;
    wp::int32* var_78;
    const wp::int32 var_79 = 1;
    wp::int32 var_80;
    wp::vec_t<3, wp::float32>* var_81;
    wp::vec_t<3, wp::float32> var_82;
    const wp::int32 var_83 = 2;
    wp::vec_t<3, wp::float32> var_84;
    wp::vec_t<3, wp::float32> var_85;
    wp::vec_t<3, wp::float32> var_86;
    wp::vec_t<3, wp::float32> var_87;
    wp::vec_t<3, wp::float32> var_88;
    wp::vec_t<3, wp::float32> var_89;
    bool var_90;
    const wp::int32 var_91 = 4;
    bool var_92;
    const wp::int32 var_93 = 5;
    bool var_94;
    wp::int32* var_95;
    wp::int32 var_96;
    const wp::int32 var_97 = 1;
    wp::int32 var_98;
    wp::vec_t<3, wp::float32>* var_99;
    wp::vec_t<3, wp::float32> var_100;
    const wp::int32 var_101 = 2;
    wp::vec_t<3, wp::float32> var_102;
    wp::vec_t<6, wp::float32>* var_103;
    wp::vec_t<6, wp::float32> var_104;
    const wp::int32 var_105 = 2;
    wp::vec_t<6, wp::float32> var_106;
    wp::int32* var_107;
    const wp::int32 var_108 = 1;
    wp::int32 var_109;
    wp::vec_t<3, wp::float32>* var_110;
    wp::vec_t<3, wp::float32> var_111;
    const wp::int32 var_112 = 2;
    wp::vec_t<3, wp::float32> var_113;
    wp::vec_t<3, wp::float32> var_114;
    wp::vec_t<3, wp::float32> var_115;
    wp::vec_t<3, wp::float32> var_116;
    wp::vec_t<3, wp::float32> var_117;
    wp::vec_t<3, wp::float32> var_118;
    bool var_119;
    wp::vec_t<3, wp::float32> var_120;
    wp::vec_t<3, wp::float32> var_121;
    wp::float32 var_122;
    wp::vec_t<3, wp::float32> var_123;
    wp::vec_t<3, wp::float32> var_124;
    wp::vec_t<3, wp::float32> var_125;
    wp::vec_t<3, wp::float32> var_126;
    wp::vec_t<3, wp::float32> var_127;
    wp::vec_t<3, wp::float32> var_128;
    wp::vec_t<3, wp::float32> var_129;
    wp::vec_t<3, wp::float32> var_130;
    wp::vec_t<3, wp::float32> var_131;
    wp::vec_t<3, wp::float32> var_132;
    wp::vec_t<3, wp::float32> var_133;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::vec_t<3, wp::float32> var_136;
    wp::vec_t<3, wp::float32> var_137;
    const wp::float32 var_138 = 1e-15;
    bool var_139;
    wp::vec_t<3, wp::float32> var_140;
    const wp::float32 var_141 = 0.0;
    wp::vec_t<3, wp::float32> var_142;
    wp::vec_t<3, wp::float32> var_143;
    wp::int32* var_144;
    wp::int32 var_145;
    const wp::int32 var_146 = 1;
    wp::int32 var_147;
    wp::int32* var_148;
    wp::int32 var_149;
    const wp::int32 var_150 = 1;
    wp::int32 var_151;
    const wp::float32 var_152 = 1.0;
    wp::float32 var_153;
    wp::float32 var_154;
    wp::float32 var_155;
    const wp::int32 var_156 = 1;
    wp::int32 var_157;
    //---------
    // forward
    // def _tendon_dot(                                                                       <L 2695>
    // worldid, tenid = wp.tid()                                                              <L 2729>
    builtin_tid2d(var_0, var_1);
    // armature = util_misc.tendon_armature_total(                                            <L 2731>
    // tendon_actuatorid, tendon_armature, actuator_trntype, actuator_trnid, actuator_armature, actuator_gear, worldid, tenid       <L 2732>
    var_2 = tendon_armature_total_0(var_tendon_actuatorid, var_tendon_armature, var_actuator_trntype, var_actuator_trnid, var_actuator_armature, var_actuator_gear, var_0, var_1);
    // if armature == 0.0:                                                                    <L 2734>
    var_4 = (var_2 == var_3);
    if (var_4) {
        // return                                                                             <L 2735>
        return;
    }
    // if tendon_type[tenid] == TendonType.FIXED:                                             <L 2738>
    var_5 = wp::address(var_tendon_type, var_1);
    var_9 = wp::load(var_5, var_tendon_type, var_8);
    var_7 = (var_9 == var_6);
    if (var_7) {
        // return                                                                             <L 2739>
        return;
    }
    // adr = tendon_adr[tenid]                                                                <L 2742>
    var_10 = wp::address(var_tendon_adr, var_1);
    var_13 = wp::load(var_10, var_tendon_adr, var_12);
    var_11 = wp::copy(var_13);
    // divisor = float(1.0)                                                                   <L 2743>
    var_15 = wp::float(var_14);
    // num = tendon_num[tenid]                                                                <L 2744>
    var_16 = wp::address(var_tendon_num, var_1);
    var_19 = wp::load(var_16, var_tendon_num, var_18);
    var_17 = wp::copy(var_19);
    // j = int(0)                                                                             <L 2745>
    var_21 = wp::int(var_20);
    // while j < num - 1:                                                                     <L 2746>
    start_while_2:;
    var_23 = wp::sub(var_17, var_22);
    var_24 = (var_21 < var_23);
    if ((var_24) == false) goto end_while_2;
        // type0 = wrap_type[adr + j + 0]                                                     <L 2748>
        var_25 = wp::add(var_11, var_21);
        var_27 = wp::add(var_25, var_26);
        var_28 = wp::address(var_wrap_type, var_27);
        var_31 = wp::load(var_28, var_wrap_type, var_30);
        var_29 = wp::copy(var_31);
        // type1 = wrap_type[adr + j + 1]                                                     <L 2749>
        var_32 = wp::add(var_11, var_21);
        var_34 = wp::add(var_32, var_33);
        var_35 = wp::address(var_wrap_type, var_34);
        var_38 = wp::load(var_35, var_wrap_type, var_37);
        var_36 = wp::copy(var_38);
        // id0 = wrap_objid[adr + j + 0]                                                      <L 2750>
        var_39 = wp::add(var_11, var_21);
        var_41 = wp::add(var_39, var_40);
        var_42 = wp::address(var_wrap_objid, var_41);
        var_45 = wp::load(var_42, var_wrap_objid, var_44);
        var_43 = wp::copy(var_45);
        // id1 = wrap_objid[adr + j + 1]                                                      <L 2751>
        var_46 = wp::add(var_11, var_21);
        var_48 = wp::add(var_46, var_47);
        var_49 = wp::address(var_wrap_objid, var_48);
        var_52 = wp::load(var_49, var_wrap_objid, var_51);
        var_50 = wp::copy(var_52);
        // pulley = WrapType.PULLEY                                                           <L 2754>
        // if (type0 == pulley) or (type1 == pulley):                                         <L 2755>
        var_55 = (var_29 == var_53);
        var_54 = var_55;
        if (!var_54) {
            var_56 = (var_36 == var_53);
            var_54 = var_54 || var_56;
        }
        if (var_54) {
            // if type0 == pulley:                                                            <L 2757>
            var_57 = (var_29 == var_53);
            if (var_57) {
                // divisor = wrap_prm[adr + j]                                                <L 2758>
                var_58 = wp::add(var_11, var_21);
                var_59 = wp::address(var_wrap_prm, var_58);
                var_62 = wp::load(var_59, var_wrap_prm, var_61);
                var_60 = wp::copy(var_62);
            }
            var_63 = wp::where(var_57, var_60, var_15);
            // j += 1                                                                         <L 2760>
            var_65 = wp::add(var_21, var_64);
            // continue                                                                       <L 2761>
            wp::assign(var_15, var_63);
            wp::assign(var_21, var_65);
            goto start_while_2;
        }
        // wpnt0 = site_xpos_in[worldid, id0]                                                 <L 2764>
        var_66 = wp::address(var_site_xpos_in, var_0, var_43);
        var_69 = wp::load(var_66, var_site_xpos_in, var_68);
        var_67 = wp::copy(var_69);
        // wbody0 = site_bodyid[id0]                                                          <L 2766>
        var_70 = wp::address(var_site_bodyid, var_43);
        var_73 = wp::load(var_70, var_site_bodyid, var_72);
        var_71 = wp::copy(var_73);
        // cvel0 = cvel_in[worldid, wbody0]                                                   <L 2767>
        var_74 = wp::address(var_cvel_in, var_0, var_71);
        var_77 = wp::load(var_74, var_cvel_in, var_76);
        var_75 = wp::copy(var_77);
        // subtree_com0 = subtree_com_in[worldid, body_rootid[wbody0]]                        <L 2768>
        var_78 = wp::address(var_body_rootid, var_71);
        var_80 = wp::load(var_78, var_body_rootid, var_79);
        var_81 = wp::address(var_subtree_com_in, var_0, var_80);
        var_84 = wp::load(var_81, var_subtree_com_in, var_83);
        var_82 = wp::copy(var_84);
        // offset0 = wpnt0 - subtree_com0                                                     <L 2769>
        var_85 = wp::sub(var_67, var_82);
        // pvel_lin0 = wp.spatial_bottom(cvel0) - wp.cross(offset0, wp.spatial_top(cvel0))       <L 2770>
        var_86 = wp::spatial_bottom(var_75);
        var_87 = wp::spatial_top(var_75);
        var_88 = wp::cross(var_85, var_87);
        var_89 = wp::sub(var_86, var_88);
        // if (type1 == WrapType.SPHERE) or (type1 == WrapType.CYLINDER):                     <L 2773>
        var_92 = (var_36 == var_91);
        var_90 = var_92;
        if (!var_90) {
            var_94 = (var_36 == var_93);
            var_90 = var_90 || var_94;
        }
        if (var_90) {
            // return                                                                         <L 2775>
            return;
        }
        // wbody1 = site_bodyid[id1]                                                          <L 2778>
        var_95 = wp::address(var_site_bodyid, var_50);
        var_98 = wp::load(var_95, var_site_bodyid, var_97);
        var_96 = wp::copy(var_98);
        // wpnt1 = site_xpos_in[worldid, id1]                                                 <L 2779>
        var_99 = wp::address(var_site_xpos_in, var_0, var_50);
        var_102 = wp::load(var_99, var_site_xpos_in, var_101);
        var_100 = wp::copy(var_102);
        // cvel1 = cvel_in[worldid, wbody1]                                                   <L 2781>
        var_103 = wp::address(var_cvel_in, var_0, var_96);
        var_106 = wp::load(var_103, var_cvel_in, var_105);
        var_104 = wp::copy(var_106);
        // subtree_com1 = subtree_com_in[worldid, body_rootid[wbody1]]                        <L 2782>
        var_107 = wp::address(var_body_rootid, var_96);
        var_109 = wp::load(var_107, var_body_rootid, var_108);
        var_110 = wp::address(var_subtree_com_in, var_0, var_109);
        var_113 = wp::load(var_110, var_subtree_com_in, var_112);
        var_111 = wp::copy(var_113);
        // offset1 = wpnt1 - subtree_com1                                                     <L 2783>
        var_114 = wp::sub(var_100, var_111);
        // pvel_lin1 = wp.spatial_bottom(cvel1) - wp.cross(offset1, wp.spatial_top(cvel1))       <L 2784>
        var_115 = wp::spatial_bottom(var_104);
        var_116 = wp::spatial_top(var_104);
        var_117 = wp::cross(var_114, var_116);
        var_118 = wp::sub(var_115, var_117);
        // if wbody0 != wbody1:                                                               <L 2787>
        var_119 = (var_71 != var_96);
        if (var_119) {
            // dpnt, norm = math.normalize_with_norm(wpnt1 - wpnt0)                           <L 2789>
            var_120 = wp::sub(var_100, var_67);
            normalize_with_norm_0(var_120, var_121, var_122);
            // wvel0 = wp.spatial_bottom(cvel0) - wp.cross(wpnt0 - subtree_com0, wp.spatial_top(cvel0))       <L 2792>
            var_123 = wp::spatial_bottom(var_75);
            var_124 = wp::sub(var_67, var_82);
            var_125 = wp::spatial_top(var_75);
            var_126 = wp::cross(var_124, var_125);
            var_127 = wp::sub(var_123, var_126);
            // wvel1 = wp.spatial_bottom(cvel1) - wp.cross(wpnt1 - subtree_com1, wp.spatial_top(cvel1))       <L 2793>
            var_128 = wp::spatial_bottom(var_104);
            var_129 = wp::sub(var_100, var_111);
            var_130 = wp::spatial_top(var_104);
            var_131 = wp::cross(var_129, var_130);
            var_132 = wp::sub(var_128, var_131);
            // dvel = wvel1 - wvel0                                                           <L 2794>
            var_133 = wp::sub(var_132, var_127);
            // dot = wp.dot(dpnt, dvel)                                                       <L 2795>
            var_134 = wp::dot(var_121, var_133);
            // dvel += dpnt * (-dot)                                                          <L 2796>
            var_135 = wp::neg(var_134);
            var_136 = wp::mul(var_121, var_135);
            var_137 = wp::add(var_133, var_136);
            // if norm > MJ_MINVAL:                                                           <L 2797>
            var_139 = (var_122 > var_138);
            if (var_139) {
                // dvel /= norm                                                               <L 2798>
                var_140 = wp::div(var_137, var_122);
            }
            else {
                // dvel = wp.vec3(0.0)                                                        <L 2800>
                var_142 = wp::vec_t<3, wp::float32>(var_141);
            }
            var_143 = wp::where(var_139, var_140, var_142);
            // rownnz = ten_J_rownnz[tenid]                                                   <L 2802>
            var_144 = wp::address(var_ten_J_rownnz, var_1);
            var_147 = wp::load(var_144, var_ten_J_rownnz, var_146);
            var_145 = wp::copy(var_147);
            // rowadr = ten_J_rowadr[tenid]                                                   <L 2803>
            var_148 = wp::address(var_ten_J_rowadr, var_1);
            var_151 = wp::load(var_148, var_ten_J_rowadr, var_150);
            var_149 = wp::copy(var_151);
            // inv_divisor = math.safe_div(float(1.0), divisor)                               <L 2804>
            var_153 = wp::float(var_152);
            var_154 = safe_div_0(var_153, var_15);
            // _accumulate_jac_dot_chain(                                                     <L 2807>
            // body_parentid,                                                                 <L 2808>
            // body_dofnum,                                                                   <L 2809>
            // body_dofadr,                                                                   <L 2810>
            // jnt_type,                                                                      <L 2811>
            // jnt_dofadr,                                                                    <L 2812>
            // dof_jntid,                                                                     <L 2813>
            // ten_J_colind,                                                                  <L 2814>
            // cdof_in,                                                                       <L 2815>
            // cvel_in,                                                                       <L 2816>
            // cdof_dot_in,                                                                   <L 2817>
            // offset0,                                                                       <L 2818>
            // pvel_lin0,                                                                     <L 2819>
            // dpnt,                                                                          <L 2820>
            // dvel,                                                                          <L 2821>
            // wbody0,                                                                        <L 2822>
            // rowadr,                                                                        <L 2823>
            // rownnz,                                                                        <L 2824>
            // -inv_divisor,                                                                  <L 2825>
            var_155 = wp::neg(var_154);
            // worldid,                                                                       <L 2826>
            // ten_Jdot_out,                                                                  <L 2827>
            _accumulate_jac_dot_chain_0(var_body_parentid, var_body_dofnum, var_body_dofadr, var_jnt_type, var_jnt_dofadr, var_dof_jntid, var_ten_J_colind, var_cdof_in, var_cvel_in, var_cdof_dot_in, var_85, var_89, var_121, var_143, var_71, var_149, var_145, var_155, var_0, var_ten_Jdot_out);
            // _accumulate_jac_dot_chain(                                                     <L 2829>
            // body_parentid,                                                                 <L 2830>
            // body_dofnum,                                                                   <L 2831>
            // body_dofadr,                                                                   <L 2832>
            // jnt_type,                                                                      <L 2833>
            // jnt_dofadr,                                                                    <L 2834>
            // dof_jntid,                                                                     <L 2835>
            // ten_J_colind,                                                                  <L 2836>
            // cdof_in,                                                                       <L 2837>
            // cvel_in,                                                                       <L 2838>
            // cdof_dot_in,                                                                   <L 2839>
            // offset1,                                                                       <L 2840>
            // pvel_lin1,                                                                     <L 2841>
            // dpnt,                                                                          <L 2842>
            // dvel,                                                                          <L 2843>
            // wbody1,                                                                        <L 2844>
            // rowadr,                                                                        <L 2845>
            // rownnz,                                                                        <L 2846>
            // inv_divisor,                                                                   <L 2847>
            // worldid,                                                                       <L 2848>
            // ten_Jdot_out,                                                                  <L 2849>
            _accumulate_jac_dot_chain_0(var_body_parentid, var_body_dofnum, var_body_dofadr, var_jnt_type, var_jnt_dofadr, var_dof_jntid, var_ten_J_colind, var_cdof_in, var_cvel_in, var_cdof_dot_in, var_114, var_118, var_121, var_143, var_96, var_149, var_145, var_154, var_0, var_ten_Jdot_out);
        }
        // j += 1                                                                             <L 2853>
        var_157 = wp::add(var_21, var_156);
        wp::assign(var_21, var_157);
    goto start_while_2;
    end_while_2:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _tendon_dot_ecb499a6_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__tendon_dot_ecb499a6 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _tendon_dot_ecb499a6_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _tendon_dot_ecb499a6_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _tendon_dot_ecb499a6_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__tendon_dot_ecb499a6 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _tendon_dot_ecb499a6_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _tendon_dot_ecb499a6_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__tendon_dot_ecb499a6 *_wp_args)
{
    _tendon_dot_ecb499a6_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cam_local_to_global_ed67ebfa {
    wp::array_t<wp::int32> cam_mode;
    wp::array_t<wp::int32> cam_bodyid;
    wp::array_t<wp::int32> cam_targetbodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> cam_pos;
    wp::array_t<wp::quat_t<wp::float32>> cam_quat;
    wp::array_t<wp::vec_t<3, wp::float32>> cam_poscom0;
    wp::array_t<wp::vec_t<3, wp::float32>> cam_pos0;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> cam_mat0;
    wp::array_t<wp::vec_t<3, wp::float32>> xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> cam_xpos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> cam_xmat_out;
};


template <bool wp_linear_contiguous>
static void _cam_local_to_global_ed67ebfa_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cam_local_to_global_ed67ebfa *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_cam_mode = _wp_args->cam_mode;
    wp::array_t<wp::int32> var_cam_bodyid = _wp_args->cam_bodyid;
    wp::array_t<wp::int32> var_cam_targetbodyid = _wp_args->cam_targetbodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_cam_pos = _wp_args->cam_pos;
    wp::array_t<wp::quat_t<wp::float32>> var_cam_quat = _wp_args->cam_quat;
    wp::array_t<wp::vec_t<3, wp::float32>> var_cam_poscom0 = _wp_args->cam_poscom0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_cam_pos0 = _wp_args->cam_pos0;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_cam_mat0 = _wp_args->cam_mat0;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xpos_in = _wp_args->xpos_in;
    wp::array_t<wp::quat_t<wp::float32>> var_xquat_in = _wp_args->xquat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_cam_xpos_out = _wp_args->cam_xpos_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_cam_xmat_out = _wp_args->cam_xmat_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::shape_t* var_2;
    const wp::int32 var_3 = 0;
    wp::int32 var_4;
    wp::shape_t var_5;
    wp::int32 var_6;
    wp::shape_t* var_7;
    const wp::int32 var_8 = 0;
    wp::int32 var_9;
    wp::shape_t var_10;
    wp::int32 var_11;
    bool var_12;
    wp::int32* var_13;
    const wp::int32 var_14 = 3;
    bool var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    wp::int32* var_18;
    const wp::int32 var_19 = 4;
    bool var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    bool var_23;
    wp::int32* var_24;
    const wp::int32 var_25 = 0;
    bool var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    bool var_29;
    wp::int32* var_30;
    wp::int32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::vec_t<3, wp::float32>* var_34;
    wp::vec_t<3, wp::float32> var_35;
    const wp::int32 var_36 = 2;
    wp::vec_t<3, wp::float32> var_37;
    wp::quat_t<wp::float32>* var_38;
    wp::quat_t<wp::float32> var_39;
    const wp::int32 var_40 = 2;
    wp::quat_t<wp::float32> var_41;
    wp::vec_t<3, wp::float32>* var_42;
    wp::vec_t<3, wp::float32> var_43;
    const wp::int32 var_44 = 2;
    wp::vec_t<3, wp::float32> var_45;
    wp::vec_t<3, wp::float32> var_46;
    wp::quat_t<wp::float32>* var_47;
    wp::quat_t<wp::float32> var_48;
    const wp::int32 var_49 = 2;
    wp::quat_t<wp::float32> var_50;
    wp::mat_t<3, 3, wp::float32> var_51;
    wp::int32* var_52;
    const wp::int32 var_53 = 1;
    bool var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    wp::shape_t* var_57;
    const wp::int32 var_58 = 0;
    wp::int32 var_59;
    wp::shape_t var_60;
    wp::int32 var_61;
    wp::mat_t<3, 3, wp::float32>* var_62;
    wp::mat_t<3, 3, wp::float32> var_63;
    const wp::int32 var_64 = 2;
    wp::mat_t<3, 3, wp::float32> var_65;
    wp::int32* var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    wp::vec_t<3, wp::float32>* var_69;
    wp::vec_t<3, wp::float32> var_70;
    const wp::int32 var_71 = 2;
    wp::vec_t<3, wp::float32> var_72;
    wp::shape_t* var_73;
    const wp::int32 var_74 = 0;
    wp::int32 var_75;
    wp::shape_t var_76;
    wp::int32 var_77;
    wp::vec_t<3, wp::float32>* var_78;
    wp::vec_t<3, wp::float32> var_79;
    const wp::int32 var_80 = 2;
    wp::vec_t<3, wp::float32> var_81;
    wp::int32* var_82;
    const wp::int32 var_83 = 2;
    bool var_84;
    const wp::int32 var_85 = 1;
    wp::int32 var_86;
    wp::shape_t* var_87;
    const wp::int32 var_88 = 0;
    wp::int32 var_89;
    wp::shape_t var_90;
    wp::int32 var_91;
    wp::mat_t<3, 3, wp::float32>* var_92;
    wp::mat_t<3, 3, wp::float32> var_93;
    const wp::int32 var_94 = 2;
    wp::mat_t<3, 3, wp::float32> var_95;
    wp::int32* var_96;
    const wp::int32 var_97 = 1;
    wp::int32 var_98;
    wp::vec_t<3, wp::float32>* var_99;
    wp::shape_t* var_100;
    const wp::int32 var_101 = 0;
    wp::int32 var_102;
    wp::shape_t var_103;
    wp::int32 var_104;
    wp::vec_t<3, wp::float32>* var_105;
    wp::vec_t<3, wp::float32> var_106;
    const wp::int32 var_107 = 2;
    wp::vec_t<3, wp::float32> var_108;
    const wp::int32 var_109 = 2;
    wp::vec_t<3, wp::float32> var_110;
    bool var_111;
    wp::int32* var_112;
    const wp::int32 var_113 = 3;
    bool var_114;
    const wp::int32 var_115 = 1;
    wp::int32 var_116;
    wp::int32* var_117;
    const wp::int32 var_118 = 4;
    bool var_119;
    const wp::int32 var_120 = 1;
    wp::int32 var_121;
    wp::int32* var_122;
    wp::int32 var_123;
    const wp::int32 var_124 = 1;
    wp::int32 var_125;
    wp::vec_t<3, wp::float32>* var_126;
    wp::vec_t<3, wp::float32> var_127;
    const wp::int32 var_128 = 2;
    wp::vec_t<3, wp::float32> var_129;
    wp::quat_t<wp::float32>* var_130;
    wp::quat_t<wp::float32> var_131;
    const wp::int32 var_132 = 2;
    wp::quat_t<wp::float32> var_133;
    wp::vec_t<3, wp::float32>* var_134;
    wp::vec_t<3, wp::float32> var_135;
    const wp::int32 var_136 = 2;
    wp::vec_t<3, wp::float32> var_137;
    wp::vec_t<3, wp::float32> var_138;
    wp::int32* var_139;
    const wp::int32 var_140 = 1;
    wp::int32 var_141;
    wp::vec_t<3, wp::float32>* var_142;
    wp::vec_t<3, wp::float32> var_143;
    const wp::int32 var_144 = 2;
    wp::vec_t<3, wp::float32> var_145;
    wp::int32* var_146;
    const wp::int32 var_147 = 4;
    bool var_148;
    const wp::int32 var_149 = 1;
    wp::int32 var_150;
    wp::int32* var_151;
    const wp::int32 var_152 = 1;
    wp::int32 var_153;
    wp::vec_t<3, wp::float32>* var_154;
    wp::vec_t<3, wp::float32> var_155;
    const wp::int32 var_156 = 2;
    wp::vec_t<3, wp::float32> var_157;
    wp::vec_t<3, wp::float32> var_158;
    wp::vec_t<3, wp::float32>* var_159;
    wp::vec_t<3, wp::float32> var_160;
    const wp::int32 var_161 = 2;
    wp::vec_t<3, wp::float32> var_162;
    wp::vec_t<3, wp::float32> var_163;
    const wp::float32 var_164 = 0.0;
    const wp::float32 var_165 = 0.0;
    const wp::float32 var_166 = 1.0;
    wp::vec_t<3, wp::float32> var_167;
    wp::vec_t<3, wp::float32> var_168;
    wp::vec_t<3, wp::float32> var_169;
    wp::vec_t<3, wp::float32> var_170;
    wp::vec_t<3, wp::float32> var_171;
    const wp::int32 var_172 = 0;
    wp::float32 var_173;
    const wp::int32 var_174 = 0;
    wp::float32 var_175;
    const wp::int32 var_176 = 0;
    wp::float32 var_177;
    const wp::int32 var_178 = 1;
    wp::float32 var_179;
    const wp::int32 var_180 = 1;
    wp::float32 var_181;
    const wp::int32 var_182 = 1;
    wp::float32 var_183;
    const wp::int32 var_184 = 2;
    wp::float32 var_185;
    const wp::int32 var_186 = 2;
    wp::float32 var_187;
    const wp::int32 var_188 = 2;
    wp::float32 var_189;
    wp::mat_t<3, 3, wp::float32> var_190;
    wp::int32* var_191;
    wp::int32 var_192;
    const wp::int32 var_193 = 1;
    wp::int32 var_194;
    wp::vec_t<3, wp::float32>* var_195;
    wp::vec_t<3, wp::float32> var_196;
    const wp::int32 var_197 = 2;
    wp::vec_t<3, wp::float32> var_198;
    wp::quat_t<wp::float32>* var_199;
    wp::quat_t<wp::float32> var_200;
    const wp::int32 var_201 = 2;
    wp::quat_t<wp::float32> var_202;
    wp::vec_t<3, wp::float32>* var_203;
    wp::vec_t<3, wp::float32> var_204;
    const wp::int32 var_205 = 2;
    wp::vec_t<3, wp::float32> var_206;
    wp::vec_t<3, wp::float32> var_207;
    wp::quat_t<wp::float32>* var_208;
    wp::quat_t<wp::float32> var_209;
    const wp::int32 var_210 = 2;
    wp::quat_t<wp::float32> var_211;
    wp::mat_t<3, 3, wp::float32> var_212;
    wp::int32 var_213;
    wp::vec_t<3, wp::float32> var_214;
    wp::quat_t<wp::float32> var_215;
    wp::int32 var_216;
    wp::vec_t<3, wp::float32> var_217;
    wp::quat_t<wp::float32> var_218;
    //---------
    // forward
    // def _cam_local_to_global(                                                              <L 1097>
    // worldid, camid = wp.tid()                                                              <L 1115>
    builtin_tid2d(var_0, var_1);
    // cam_pos_id = worldid % cam_pos.shape[0]                                                <L 1116>
    var_2 = &(var_cam_pos.shape);
    var_5 = wp::load(var_2);
    var_4 = wp::extract(var_5, var_3);
    var_6 = wp::mod(var_0, var_4);
    // cam_quat_id = worldid % cam_quat.shape[0]                                              <L 1117>
    var_7 = &(var_cam_quat.shape);
    var_10 = wp::load(var_7);
    var_9 = wp::extract(var_10, var_8);
    var_11 = wp::mod(var_0, var_9);
    // is_target_cam = (cam_mode[camid] == CamLightType.TARGETBODY) or (cam_mode[camid] == CamLightType.TARGETBODYCOM)       <L 1118>
    var_13 = wp::address(var_cam_mode, var_1);
    var_17 = wp::load(var_13, var_cam_mode, var_16);
    var_15 = (var_17 == var_14);
    var_12 = var_15;
    if (!var_12) {
        var_18 = wp::address(var_cam_mode, var_1);
        var_22 = wp::load(var_18, var_cam_mode, var_21);
        var_20 = (var_22 == var_19);
        var_12 = var_12 || var_20;
    }
    // invalid_target = is_target_cam and (cam_targetbodyid[camid] < 0)                       <L 1119>
    var_23 = var_12;
    if (var_23) {
        var_24 = wp::address(var_cam_targetbodyid, var_1);
        var_28 = wp::load(var_24, var_cam_targetbodyid, var_27);
        var_26 = (var_28 < var_25);
        var_23 = var_23 && var_26;
    }
    // if invalid_target:                                                                     <L 1120>
    var_29 = wp::copy(var_23);
    if (var_29) {
        // bodyid = cam_bodyid[camid]                                                         <L 1121>
        var_30 = wp::address(var_cam_bodyid, var_1);
        var_33 = wp::load(var_30, var_cam_bodyid, var_32);
        var_31 = wp::copy(var_33);
        // xpos = xpos_in[worldid, bodyid]                                                    <L 1122>
        var_34 = wp::address(var_xpos_in, var_0, var_31);
        var_37 = wp::load(var_34, var_xpos_in, var_36);
        var_35 = wp::copy(var_37);
        // xquat = xquat_in[worldid, bodyid]                                                  <L 1123>
        var_38 = wp::address(var_xquat_in, var_0, var_31);
        var_41 = wp::load(var_38, var_xquat_in, var_40);
        var_39 = wp::copy(var_41);
        // cam_xpos_out[worldid, camid] = xpos + math.rot_vec_quat(cam_pos[cam_pos_id, camid], xquat)       <L 1124>
        var_42 = wp::address(var_cam_pos, var_6, var_1);
        var_45 = wp::load(var_42, var_cam_pos, var_44);
        var_43 = rot_vec_quat_0(var_45, var_39);
        var_46 = wp::add(var_35, var_43);
        wp::array_store(var_cam_xpos_out, var_0, var_1, var_46);
        // cam_xmat_out[worldid, camid] = math.quat_to_mat(math.mul_quat(xquat, cam_quat[cam_quat_id, camid]))       <L 1125>
        var_47 = wp::address(var_cam_quat, var_11, var_1);
        var_50 = wp::load(var_47, var_cam_quat, var_49);
        var_48 = mul_quat_0(var_39, var_50);
        var_51 = quat_to_mat_0(var_48);
        wp::array_store(var_cam_xmat_out, var_0, var_1, var_51);
    }
    else {
        // elif cam_mode[camid] == CamLightType.TRACK:                                        <L 1126>
        var_52 = wp::address(var_cam_mode, var_1);
        var_56 = wp::load(var_52, var_cam_mode, var_55);
        var_54 = (var_56 == var_53);
        if (var_54) {
            // cam_xmat_out[worldid, camid] = cam_mat0[worldid % cam_mat0.shape[0], camid]       <L 1127>
            var_57 = &(var_cam_mat0.shape);
            var_60 = wp::load(var_57);
            var_59 = wp::extract(var_60, var_58);
            var_61 = wp::mod(var_0, var_59);
            var_62 = wp::address(var_cam_mat0, var_61, var_1);
            var_65 = wp::load(var_62, var_cam_mat0, var_64);
            var_63 = wp::copy(var_65);
            wp::array_store(var_cam_xmat_out, var_0, var_1, var_63);
            // body_xpos = xpos_in[worldid, cam_bodyid[camid]]                                <L 1128>
            var_66 = wp::address(var_cam_bodyid, var_1);
            var_68 = wp::load(var_66, var_cam_bodyid, var_67);
            var_69 = wp::address(var_xpos_in, var_0, var_68);
            var_72 = wp::load(var_69, var_xpos_in, var_71);
            var_70 = wp::copy(var_72);
            // cam_xpos_out[worldid, camid] = body_xpos + cam_pos0[worldid % cam_pos0.shape[0], camid]       <L 1129>
            var_73 = &(var_cam_pos0.shape);
            var_76 = wp::load(var_73);
            var_75 = wp::extract(var_76, var_74);
            var_77 = wp::mod(var_0, var_75);
            var_78 = wp::address(var_cam_pos0, var_77, var_1);
            var_81 = wp::load(var_78, var_cam_pos0, var_80);
            var_79 = wp::add(var_70, var_81);
            wp::array_store(var_cam_xpos_out, var_0, var_1, var_79);
        }
        else {
            // elif cam_mode[camid] == CamLightType.TRACKCOM:                                 <L 1130>
            var_82 = wp::address(var_cam_mode, var_1);
            var_86 = wp::load(var_82, var_cam_mode, var_85);
            var_84 = (var_86 == var_83);
            if (var_84) {
                // cam_xmat_out[worldid, camid] = cam_mat0[worldid % cam_mat0.shape[0], camid]       <L 1131>
                var_87 = &(var_cam_mat0.shape);
                var_90 = wp::load(var_87);
                var_89 = wp::extract(var_90, var_88);
                var_91 = wp::mod(var_0, var_89);
                var_92 = wp::address(var_cam_mat0, var_91, var_1);
                var_95 = wp::load(var_92, var_cam_mat0, var_94);
                var_93 = wp::copy(var_95);
                wp::array_store(var_cam_xmat_out, var_0, var_1, var_93);
                // cam_xpos_out[worldid, camid] = (                                           <L 1132>
                // subtree_com_in[worldid, cam_bodyid[camid]] + cam_poscom0[worldid % cam_poscom0.shape[0], camid]       <L 1133>
                var_96 = wp::address(var_cam_bodyid, var_1);
                var_98 = wp::load(var_96, var_cam_bodyid, var_97);
                var_99 = wp::address(var_subtree_com_in, var_0, var_98);
                var_100 = &(var_cam_poscom0.shape);
                var_103 = wp::load(var_100);
                var_102 = wp::extract(var_103, var_101);
                var_104 = wp::mod(var_0, var_102);
                var_105 = wp::address(var_cam_poscom0, var_104, var_1);
                var_108 = wp::load(var_99, var_subtree_com_in, var_107);
                var_110 = wp::load(var_105, var_cam_poscom0, var_109);
                var_106 = wp::add(var_108, var_110);
                // cam_xpos_out[worldid, camid] = (                                           <L 1132>
                wp::array_store(var_cam_xpos_out, var_0, var_1, var_106);
            }
            else {
                // elif cam_mode[camid] == CamLightType.TARGETBODY or cam_mode[camid] == CamLightType.TARGETBODYCOM:       <L 1135>
                var_112 = wp::address(var_cam_mode, var_1);
                var_116 = wp::load(var_112, var_cam_mode, var_115);
                var_114 = (var_116 == var_113);
                var_111 = var_114;
                if (!var_111) {
                    var_117 = wp::address(var_cam_mode, var_1);
                    var_121 = wp::load(var_117, var_cam_mode, var_120);
                    var_119 = (var_121 == var_118);
                    var_111 = var_111 || var_119;
                }
                if (var_111) {
                    // bodyid = cam_bodyid[camid]                                             <L 1136>
                    var_122 = wp::address(var_cam_bodyid, var_1);
                    var_125 = wp::load(var_122, var_cam_bodyid, var_124);
                    var_123 = wp::copy(var_125);
                    // xpos = xpos_in[worldid, bodyid]                                        <L 1137>
                    var_126 = wp::address(var_xpos_in, var_0, var_123);
                    var_129 = wp::load(var_126, var_xpos_in, var_128);
                    var_127 = wp::copy(var_129);
                    // xquat = xquat_in[worldid, bodyid]                                      <L 1138>
                    var_130 = wp::address(var_xquat_in, var_0, var_123);
                    var_133 = wp::load(var_130, var_xquat_in, var_132);
                    var_131 = wp::copy(var_133);
                    // cam_xpos_out[worldid, camid] = xpos + math.rot_vec_quat(cam_pos[cam_pos_id, camid], xquat)       <L 1139>
                    var_134 = wp::address(var_cam_pos, var_6, var_1);
                    var_137 = wp::load(var_134, var_cam_pos, var_136);
                    var_135 = rot_vec_quat_0(var_137, var_131);
                    var_138 = wp::add(var_127, var_135);
                    wp::array_store(var_cam_xpos_out, var_0, var_1, var_138);
                    // pos = xpos_in[worldid, cam_targetbodyid[camid]]                        <L 1140>
                    var_139 = wp::address(var_cam_targetbodyid, var_1);
                    var_141 = wp::load(var_139, var_cam_targetbodyid, var_140);
                    var_142 = wp::address(var_xpos_in, var_0, var_141);
                    var_145 = wp::load(var_142, var_xpos_in, var_144);
                    var_143 = wp::copy(var_145);
                    // if cam_mode[camid] == CamLightType.TARGETBODYCOM:                      <L 1141>
                    var_146 = wp::address(var_cam_mode, var_1);
                    var_150 = wp::load(var_146, var_cam_mode, var_149);
                    var_148 = (var_150 == var_147);
                    if (var_148) {
                        // pos = subtree_com_in[worldid, cam_targetbodyid[camid]]             <L 1142>
                        var_151 = wp::address(var_cam_targetbodyid, var_1);
                        var_153 = wp::load(var_151, var_cam_targetbodyid, var_152);
                        var_154 = wp::address(var_subtree_com_in, var_0, var_153);
                        var_157 = wp::load(var_154, var_subtree_com_in, var_156);
                        var_155 = wp::copy(var_157);
                    }
                    var_158 = wp::where(var_148, var_155, var_143);
                    // mat_3 = wp.normalize(cam_xpos_out[worldid, camid] - pos)               <L 1144>
                    var_159 = wp::address(var_cam_xpos_out, var_0, var_1);
                    var_162 = wp::load(var_159, var_cam_xpos_out, var_161);
                    var_160 = wp::sub(var_162, var_158);
                    var_163 = wp::normalize(var_160);
                    // mat_1 = wp.normalize(wp.cross(wp.vec3(0.0, 0.0, 1.0), mat_3))          <L 1146>
                    var_167 = wp::vec_t<3, wp::float32>(var_164, var_165, var_166);
                    var_168 = wp::cross(var_167, var_163);
                    var_169 = wp::normalize(var_168);
                    // mat_2 = wp.normalize(wp.cross(mat_3, mat_1))                           <L 1147>
                    var_170 = wp::cross(var_163, var_169);
                    var_171 = wp::normalize(var_170);
                    // cam_xmat_out[worldid, camid] = wp.mat33(                               <L 1149>
                    // mat_1[0], mat_2[0], mat_3[0],                                          <L 1150>
                    var_173 = wp::extract(var_169, var_172);
                    var_175 = wp::extract(var_171, var_174);
                    var_177 = wp::extract(var_163, var_176);
                    // mat_1[1], mat_2[1], mat_3[1],                                          <L 1151>
                    var_179 = wp::extract(var_169, var_178);
                    var_181 = wp::extract(var_171, var_180);
                    var_183 = wp::extract(var_163, var_182);
                    // mat_1[2], mat_2[2], mat_3[2]                                           <L 1152>
                    var_185 = wp::extract(var_169, var_184);
                    var_187 = wp::extract(var_171, var_186);
                    var_189 = wp::extract(var_163, var_188);
                    var_190 = wp::mat_t<3, 3, wp::float32>(var_173, var_175, var_177, var_179, var_181, var_183, var_185, var_187, var_189);
                    // cam_xmat_out[worldid, camid] = wp.mat33(                               <L 1149>
                    wp::array_store(var_cam_xmat_out, var_0, var_1, var_190);
                }
                else {
                    // bodyid = cam_bodyid[camid]                                             <L 1156>
                    var_191 = wp::address(var_cam_bodyid, var_1);
                    var_194 = wp::load(var_191, var_cam_bodyid, var_193);
                    var_192 = wp::copy(var_194);
                    // xpos = xpos_in[worldid, bodyid]                                        <L 1157>
                    var_195 = wp::address(var_xpos_in, var_0, var_192);
                    var_198 = wp::load(var_195, var_xpos_in, var_197);
                    var_196 = wp::copy(var_198);
                    // xquat = xquat_in[worldid, bodyid]                                      <L 1158>
                    var_199 = wp::address(var_xquat_in, var_0, var_192);
                    var_202 = wp::load(var_199, var_xquat_in, var_201);
                    var_200 = wp::copy(var_202);
                    // cam_xpos_out[worldid, camid] = xpos + math.rot_vec_quat(cam_pos[cam_pos_id, camid], xquat)       <L 1159>
                    var_203 = wp::address(var_cam_pos, var_6, var_1);
                    var_206 = wp::load(var_203, var_cam_pos, var_205);
                    var_204 = rot_vec_quat_0(var_206, var_200);
                    var_207 = wp::add(var_196, var_204);
                    wp::array_store(var_cam_xpos_out, var_0, var_1, var_207);
                    // cam_xmat_out[worldid, camid] = math.quat_to_mat(math.mul_quat(xquat, cam_quat[cam_quat_id, camid]))       <L 1160>
                    var_208 = wp::address(var_cam_quat, var_11, var_1);
                    var_211 = wp::load(var_208, var_cam_quat, var_210);
                    var_209 = mul_quat_0(var_200, var_211);
                    var_212 = quat_to_mat_0(var_209);
                    wp::array_store(var_cam_xmat_out, var_0, var_1, var_212);
                }
                var_213 = wp::where(var_111, var_123, var_192);
                var_214 = wp::where(var_111, var_127, var_196);
                var_215 = wp::where(var_111, var_131, var_200);
            }
        }
    }
    var_216 = wp::where(var_29, var_31, var_213);
    var_217 = wp::where(var_29, var_35, var_214);
    var_218 = wp::where(var_29, var_39, var_215);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cam_local_to_global_ed67ebfa_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cam_local_to_global_ed67ebfa *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cam_local_to_global_ed67ebfa_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cam_local_to_global_ed67ebfa_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cam_local_to_global_ed67ebfa_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cam_local_to_global_ed67ebfa *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cam_local_to_global_ed67ebfa_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cam_local_to_global_ed67ebfa_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cam_local_to_global_ed67ebfa *_wp_args)
{
    _cam_local_to_global_ed67ebfa_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__solve_LD_sparse_copy_f32f8090 {
    wp::array_t<wp::int32> qLD_block_adr;
    wp::array_t<wp::float32> y_in;
    wp::array_t<wp::float32> x_out;
};


template <bool wp_linear_contiguous>
static void _solve_LD_sparse_copy_f32f8090_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__solve_LD_sparse_copy_f32f8090 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_qLD_block_adr = _wp_args->qLD_block_adr;
    wp::array_t<wp::float32> var_y_in = _wp_args->y_in;
    wp::array_t<wp::float32> var_x_out = _wp_args->x_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    //---------
    // forward
    // def _solve_LD_sparse_copy(                                                             <L 3915>
    // worldid, dofid = wp.tid()                                                              <L 3923>
    builtin_tid2d(var_0, var_1);
    // _solve_LD_sparse_copy_fn(qLD_block_adr, y_in, worldid, dofid, x_out)                   <L 3924>
    _solve_LD_sparse_copy_fn_0(var_qLD_block_adr, var_y_in, var_0, var_1, var_x_out);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _solve_LD_sparse_copy_f32f8090_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__solve_LD_sparse_copy_f32f8090 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _solve_LD_sparse_copy_f32f8090_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _solve_LD_sparse_copy_f32f8090_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _solve_LD_sparse_copy_f32f8090_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__solve_LD_sparse_copy_f32f8090 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _solve_LD_sparse_copy_f32f8090_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _solve_LD_sparse_copy_f32f8090_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__solve_LD_sparse_copy_f32f8090 *_wp_args)
{
    _solve_LD_sparse_copy_f32f8090_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cfrc_ext_f67cbe30 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::vec_t<6, wp::float32>> xfrc_applied_in;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cfrc_ext_out;
};


template <bool wp_linear_contiguous>
static void _cfrc_ext_f67cbe30_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cfrc_ext_f67cbe30 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::vec_t<6, wp::float32>> var_xfrc_applied_in = _wp_args->xfrc_applied_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cfrc_ext_out = _wp_args->cfrc_ext_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    const wp::float32 var_4 = 0.0;
    const wp::float32 var_5 = 0.0;
    const wp::float32 var_6 = 0.0;
    const wp::float32 var_7 = 0.0;
    const wp::float32 var_8 = 0.0;
    const wp::float32 var_9 = 0.0;
    wp::vec_t<6, wp::float32> var_10;
    const wp::int32 var_11 = 0;
    wp::vec_t<6, wp::float32>* var_12;
    wp::vec_t<6, wp::float32> var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<6, wp::float32> var_15;
    wp::int32* var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::vec_t<3, wp::float32>* var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32>* var_23;
    wp::vec_t<3, wp::float32> var_24;
    const wp::int32 var_25 = 2;
    wp::vec_t<3, wp::float32> var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::vec_t<6, wp::float32> var_28;
    //---------
    // forward
    // def _cfrc_ext(                                                                         <L 1862>
    // worldid, bodyid = wp.tid()                                                             <L 1872>
    builtin_tid2d(var_0, var_1);
    // if bodyid == 0:                                                                        <L 1873>
    var_3 = (var_1 == var_2);
    if (var_3) {
        // cfrc_ext_out[worldid, 0] = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)         <L 1874>
        var_10 = wp::vec_t<6, wp::float32>({var_4, var_5, var_6, var_7, var_8, var_9});
        wp::array_store(var_cfrc_ext_out, var_0, var_11, var_10);
    }
    else {
        // xfrc_applied = xfrc_applied_in[worldid, bodyid]                                    <L 1876>
        var_12 = wp::address(var_xfrc_applied_in, var_0, var_1);
        var_15 = wp::load(var_12, var_xfrc_applied_in, var_14);
        var_13 = wp::copy(var_15);
        // subtree_com = subtree_com_in[worldid, body_rootid[bodyid]]                         <L 1877>
        var_16 = wp::address(var_body_rootid, var_1);
        var_18 = wp::load(var_16, var_body_rootid, var_17);
        var_19 = wp::address(var_subtree_com_in, var_0, var_18);
        var_22 = wp::load(var_19, var_subtree_com_in, var_21);
        var_20 = wp::copy(var_22);
        // xipos = xipos_in[worldid, bodyid]                                                  <L 1878>
        var_23 = wp::address(var_xipos_in, var_0, var_1);
        var_26 = wp::load(var_23, var_xipos_in, var_25);
        var_24 = wp::copy(var_26);
        // cfrc_ext_out[worldid, bodyid] = support.transform_force(xfrc_applied, subtree_com - xipos)       <L 1879>
        var_27 = wp::sub(var_20, var_24);
        var_28 = transform_force_1(var_13, var_27);
        wp::array_store(var_cfrc_ext_out, var_0, var_1, var_28);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cfrc_ext_f67cbe30_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_ext_f67cbe30 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cfrc_ext_f67cbe30_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cfrc_ext_f67cbe30_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cfrc_ext_f67cbe30_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_ext_f67cbe30 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cfrc_ext_f67cbe30_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cfrc_ext_f67cbe30_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cfrc_ext_f67cbe30 *_wp_args)
{
    _cfrc_ext_f67cbe30_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__flex_rod_ref_faa31510 {
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::vec_t<3, wp::float32>> body_pos;
    wp::array_t<wp::quat_t<wp::float32>> body_quat;
    wp::array_t<wp::int32> flex_vertadr;
    wp::array_t<wp::int32> flex_bendingadr;
    wp::array_t<wp::int32> flex_vertbodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_vert;
    wp::array_t<wp::float32> flex_bending;
    wp::array_t<bool> flex_rod_tail_clamped;
    wp::array_t<wp::int32> flex_rod_hingeadr;
    wp::array_t<wp::int32> flex_rod_edgeadr;
    wp::array_t<wp::int32> flex_rod_edgenum;
    wp::array_t<wp::vec_t<2, wp::int32>> flex_rodedge_vert;
    wp::array_t<bool> flex_rod_chain_valid_out;
    wp::array_t<bool> flex_rod_ref_ok_out;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rod_frame0_loc_out;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rod_frame0_ref_out;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rod_tail_loc_out;
    wp::array_t<wp::vec_t<2, wp::float32>> flex_rodhinge_om0_out;
};


template <bool wp_linear_contiguous>
static void _flex_rod_ref_faa31510_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__flex_rod_ref_faa31510 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_pos = _wp_args->body_pos;
    wp::array_t<wp::quat_t<wp::float32>> var_body_quat = _wp_args->body_quat;
    wp::array_t<wp::int32> var_flex_vertadr = _wp_args->flex_vertadr;
    wp::array_t<wp::int32> var_flex_bendingadr = _wp_args->flex_bendingadr;
    wp::array_t<wp::int32> var_flex_vertbodyid = _wp_args->flex_vertbodyid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_vert = _wp_args->flex_vert;
    wp::array_t<wp::float32> var_flex_bending = _wp_args->flex_bending;
    wp::array_t<bool> var_flex_rod_tail_clamped = _wp_args->flex_rod_tail_clamped;
    wp::array_t<wp::int32> var_flex_rod_hingeadr = _wp_args->flex_rod_hingeadr;
    wp::array_t<wp::int32> var_flex_rod_edgeadr = _wp_args->flex_rod_edgeadr;
    wp::array_t<wp::int32> var_flex_rod_edgenum = _wp_args->flex_rod_edgenum;
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_rodedge_vert = _wp_args->flex_rodedge_vert;
    wp::array_t<bool> var_flex_rod_chain_valid_out = _wp_args->flex_rod_chain_valid_out;
    wp::array_t<bool> var_flex_rod_ref_ok_out = _wp_args->flex_rod_ref_ok_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_loc_out = _wp_args->flex_rod_frame0_loc_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_ref_out = _wp_args->flex_rod_frame0_ref_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_tail_loc_out = _wp_args->flex_rod_tail_loc_out;
    wp::array_t<wp::vec_t<2, wp::float32>> var_flex_rodhinge_om0_out = _wp_args->flex_rodhinge_om0_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::float32 var_2 = 0.0;
    wp::vec_t<3, wp::float32> var_3;
    const bool var_4 = false;
    const bool var_5 = false;
    const wp::int32 var_6 = 0;
    const wp::int32 var_7 = 1;
    wp::int32* var_8;
    wp::int32 var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    bool var_14;
    const bool var_15 = false;
    const wp::int32 var_16 = 0;
    bool var_17;
    wp::int32* var_18;
    wp::int32 var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    const wp::int32 var_22 = 0;
    bool var_23;
    wp::range_t var_24;
    wp::int32 var_25;
    const wp::float32 var_26 = 0.0;
    wp::vec_t<2, wp::float32> var_27;
    wp::int32 var_28;
    wp::int32* var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 1;
    wp::int32 var_32;
    wp::int32* var_33;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::int32* var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    wp::int32 var_40;
    wp::vec_t<2, wp::int32>* var_41;
    wp::vec_t<2, wp::int32> var_42;
    const wp::int32 var_43 = 1;
    wp::vec_t<2, wp::int32> var_44;
    const wp::int32 var_45 = 0;
    wp::int32 var_46;
    wp::int32 var_47;
    wp::int32* var_48;
    wp::vec_t<3, wp::float32> var_49;
    wp::quat_t<wp::float32> var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::mat_t<3, 3, wp::float32> var_53;
    const wp::int32 var_54 = 0;
    wp::int32 var_55;
    wp::int32 var_56;
    wp::vec_t<3, wp::float32> var_57;
    const wp::int32 var_58 = 1;
    wp::int32 var_59;
    wp::int32 var_60;
    wp::vec_t<3, wp::float32> var_61;
    wp::mat_t<3, 3, wp::float32> var_62;
    wp::vec_t<3, wp::float32> var_63;
    wp::vec_t<3, wp::float32> var_64;
    wp::float32 var_65;
    const wp::float32 var_66 = 1e-15;
    bool var_67;
    wp::vec_t<3, wp::float32> var_68;
    wp::vec_t<3, wp::float32> var_69;
    wp::vec_t<3, wp::float32> var_70;
    const wp::float32 var_71 = 0.0;
    wp::float32 var_72;
    const wp::int32 var_73 = 1;
    wp::int32 var_74;
    const wp::int32 var_75 = 9;
    wp::int32 var_76;
    wp::float32* var_77;
    const wp::float32 var_78 = 0.0;
    bool var_79;
    const wp::int32 var_80 = 1;
    wp::float32 var_81;
    const wp::float32 var_82 = 0.5;
    const wp::float32 var_83 = 3.141592653589793;
    wp::float32 var_84;
    wp::float32 var_85;
    wp::float32 var_86;
    wp::float32 var_87;
    wp::vec_t<3, wp::float32> var_88;
    wp::vec_t<3, wp::float32> var_89;
    wp::vec_t<3, wp::float32> var_90;
    wp::float32 var_91;
    wp::vec_t<3, wp::float32> var_92;
    wp::vec_t<3, wp::float32> var_93;
    wp::vec_t<3, wp::float32> var_94;
    wp::vec_t<3, wp::float32> var_95;
    wp::vec_t<3, wp::float32> var_96;
    wp::vec_t<3, wp::float32> var_97;
    const wp::int32 var_98 = 0;
    const wp::int32 var_99 = 1;
    const wp::int32 var_100 = 0;
    const wp::int32 var_101 = 1;
    bool* var_102;
    bool var_103;
    const wp::int32 var_104 = 1;
    bool var_105;
    bool var_106;
    wp::range_t var_107;
    wp::int32 var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    const wp::int32 var_111 = 10;
    wp::int32 var_112;
    wp::int32 var_113;
    const wp::int32 var_114 = 6;
    wp::int32 var_115;
    wp::float32* var_116;
    const wp::float32 var_117 = 0.0;
    bool var_118;
    const wp::int32 var_119 = 1;
    wp::float32 var_120;
    const bool var_121 = true;
    bool var_122;
    bool var_123;
    wp::range_t var_124;
    wp::int32 var_125;
    wp::int32 var_126;
    const wp::int32 var_127 = 1;
    wp::int32 var_128;
    wp::vec_t<2, wp::int32>* var_129;
    const wp::int32 var_130 = 1;
    wp::int32 var_131;
    const wp::int32 var_132 = 1;
    wp::vec_t<2, wp::int32> var_133;
    wp::int32 var_134;
    wp::vec_t<3, wp::float32> var_135;
    bool var_136;
    const wp::int32 var_137 = 0;
    bool var_138;
    const wp::int32 var_139 = 1;
    wp::int32 var_140;
    wp::int32 var_141;
    wp::int32 var_142;
    const wp::int32 var_143 = 6;
    wp::int32 var_144;
    wp::float32* var_145;
    const wp::float32 var_146 = 0.0;
    bool var_147;
    const wp::int32 var_148 = 1;
    wp::float32 var_149;
    wp::vec_t<3, wp::float32> var_150;
    wp::vec_t<3, wp::float32> var_151;
    wp::float32 var_152;
    wp::float32 var_153;
    wp::float32 var_154;
    wp::float32 var_155;
    wp::float32 var_156;
    bool var_157;
    bool var_158;
    bool var_159;
    bool var_160;
    const wp::float32 var_161 = 2.0;
    wp::float32 var_162;
    wp::vec_t<3, wp::float32> var_163;
    wp::vec_t<3, wp::float32> var_164;
    wp::float32 var_165;
    wp::float32 var_166;
    wp::vec_t<2, wp::float32> var_167;
    wp::int32 var_168;
    wp::vec_t<3, wp::float32> var_169;
    wp::float32 var_170;
    bool var_171;
    wp::vec_t<3, wp::float32> var_172;
    bool var_173;
    wp::vec_t<3, wp::float32> var_174;
    wp::vec_t<3, wp::float32> var_175;
    bool var_176;
    wp::vec_t<3, wp::float32> var_177;
    wp::vec_t<3, wp::float32> var_178;
    wp::vec_t<3, wp::float32> var_179;
    wp::vec_t<3, wp::float32> var_180;
    wp::vec_t<3, wp::float32> var_181;
    bool var_182;
    wp::int32 var_183;
    wp::vec_t<2, wp::int32>* var_184;
    const wp::int32 var_185 = 1;
    wp::int32 var_186;
    const wp::int32 var_187 = 1;
    wp::vec_t<2, wp::int32> var_188;
    wp::int32 var_189;
    wp::int32* var_190;
    wp::vec_t<3, wp::float32> var_191;
    wp::quat_t<wp::float32> var_192;
    const wp::int32 var_193 = 1;
    wp::int32 var_194;
    wp::mat_t<3, 3, wp::float32> var_195;
    wp::mat_t<3, 3, wp::float32> var_196;
    wp::vec_t<3, wp::float32> var_197;
    const wp::int32 var_198 = 0;
    wp::mat_t<3, 3, wp::float32> var_199;
    wp::vec_t<3, wp::float32> var_200;
    const wp::int32 var_201 = 1;
    wp::int32 var_202;
    const bool var_203 = true;
    //---------
    // forward
    // def _flex_rod_ref(                                                                     <L 671>
    // worldid, f = wp.tid()                                                                  <L 699>
    builtin_tid2d(var_0, var_1);
    // z3 = wp.vec3(0.0)                                                                      <L 700>
    var_3 = wp::vec_t<3, wp::float32>(var_2);
    // flex_rod_chain_valid_out[worldid, f] = False                                           <L 701>
    wp::array_store(var_flex_rod_chain_valid_out, var_0, var_1, var_4);
    // flex_rod_ref_ok_out[worldid, f] = False                                                <L 702>
    wp::array_store(var_flex_rod_ref_ok_out, var_0, var_1, var_5);
    // for i in range(2):                                                                     <L 703>
    // flex_rod_frame0_loc_out[worldid, f, i] = z3                                            <L 704>
    wp::array_store(var_flex_rod_frame0_loc_out, var_0, var_1, var_6, var_3);
    // flex_rod_frame0_ref_out[worldid, f, i] = z3                                            <L 705>
    wp::array_store(var_flex_rod_frame0_ref_out, var_0, var_1, var_6, var_3);
    // flex_rod_tail_loc_out[worldid, f, i] = z3                                              <L 706>
    wp::array_store(var_flex_rod_tail_loc_out, var_0, var_1, var_6, var_3);
    // flex_rod_frame0_loc_out[worldid, f, i] = z3                                            <L 704>
    wp::array_store(var_flex_rod_frame0_loc_out, var_0, var_1, var_7, var_3);
    // flex_rod_frame0_ref_out[worldid, f, i] = z3                                            <L 705>
    wp::array_store(var_flex_rod_frame0_ref_out, var_0, var_1, var_7, var_3);
    // flex_rod_tail_loc_out[worldid, f, i] = z3                                              <L 706>
    wp::array_store(var_flex_rod_tail_loc_out, var_0, var_1, var_7, var_3);
    // nedge = flex_rod_edgenum[f]                                                            <L 708>
    var_8 = wp::address(var_flex_rod_edgenum, var_1);
    var_11 = wp::load(var_8, var_flex_rod_edgenum, var_10);
    var_9 = wp::copy(var_11);
    // nhinge = nedge - 1                                                                     <L 709>
    var_13 = wp::sub(var_9, var_12);
    // if wp.static(ROD_HINGE_SIZE != 10) or nhinge <= 0:                                     <L 710>
    var_14 = var_15;
    if (!var_14) {
        var_17 = (var_13 <= var_16);
        var_14 = var_14 || var_17;
    }
    if (var_14) {
        // return                                                                             <L 711>
        return;
    }
    // hadr = flex_rod_hingeadr[f]                                                            <L 713>
    var_18 = wp::address(var_flex_rod_hingeadr, var_1);
    var_21 = wp::load(var_18, var_flex_rod_hingeadr, var_20);
    var_19 = wp::copy(var_21);
    // if hadr >= 0:                                                                          <L 714>
    var_23 = (var_19 >= var_22);
    if (var_23) {
        // for h in range(nhinge):                                                            <L 715>
        var_24 = wp::range(var_13);
        start_for_1:;
            if (iter_cmp(var_24) == 0) goto end_for_1;
            var_25 = wp::iter_next(var_24);
            // flex_rodhinge_om0_out[worldid, hadr + h] = wp.vec2(0.0)                        <L 716>
            var_27 = wp::vec_t<2, wp::float32>(var_26);
            var_28 = wp::add(var_19, var_25);
            wp::array_store(var_flex_rodhinge_om0_out, var_0, var_28, var_27);
            goto start_for_1;
        end_for_1:;
    }
    // va = flex_vertadr[f]                                                                   <L 718>
    var_29 = wp::address(var_flex_vertadr, var_1);
    var_32 = wp::load(var_29, var_flex_vertadr, var_31);
    var_30 = wp::copy(var_32);
    // eadr = flex_rod_edgeadr[f]                                                             <L 719>
    var_33 = wp::address(var_flex_rod_edgeadr, var_1);
    var_36 = wp::load(var_33, var_flex_rod_edgeadr, var_35);
    var_34 = wp::copy(var_36);
    // bendingadr = flex_bendingadr[f]                                                        <L 720>
    var_37 = wp::address(var_flex_bendingadr, var_1);
    var_40 = wp::load(var_37, var_flex_bendingadr, var_39);
    var_38 = wp::copy(var_40);
    // verts0 = flex_rodedge_vert[eadr]                                                       <L 723>
    var_41 = wp::address(var_flex_rodedge_vert, var_34);
    var_44 = wp::load(var_41, var_flex_rodedge_vert, var_43);
    var_42 = wp::copy(var_44);
    // _p0, q0 = _rod_body_pose0(body_parentid, body_pos, body_quat, worldid, flex_vertbodyid[va + verts0[0]])       <L 724>
    var_46 = wp::extract(var_42, var_45);
    var_47 = wp::add(var_30, var_46);
    var_48 = wp::address(var_flex_vertbodyid, var_47);
    var_52 = wp::load(var_48, var_flex_vertbodyid, var_51);
    _rod_body_pose0_0(var_body_parentid, var_body_pos, var_body_quat, var_0, var_52, var_49, var_50);
    // R0 = math.quat_to_mat(q0)                                                              <L 725>
    var_53 = quat_to_mat_0(var_50);
    // xa = _rod_vert_pos0(body_parentid, body_pos, body_quat, flex_vertbodyid, flex_vert, worldid, va + verts0[0])       <L 726>
    var_55 = wp::extract(var_42, var_54);
    var_56 = wp::add(var_30, var_55);
    var_57 = _rod_vert_pos0_0(var_body_parentid, var_body_pos, var_body_quat, var_flex_vertbodyid, var_flex_vert, var_0, var_56);
    // xv = _rod_vert_pos0(body_parentid, body_pos, body_quat, flex_vertbodyid, flex_vert, worldid, va + verts0[1])       <L 727>
    var_59 = wp::extract(var_42, var_58);
    var_60 = wp::add(var_30, var_59);
    var_61 = _rod_vert_pos0_0(var_body_parentid, var_body_pos, var_body_quat, var_flex_vertbodyid, var_flex_vert, var_0, var_60);
    // t0_loc = wp.transpose(R0) @ (xv - xa)                                                  <L 728>
    var_62 = wp::transpose(var_53);
    var_63 = wp::sub(var_61, var_57);
    var_64 = wp::mul(var_62, var_63);
    // n_t0 = wp.length(t0_loc)                                                               <L 729>
    var_65 = wp::length(var_64);
    // if n_t0 < MJ_MINVAL:                                                                   <L 730>
    var_67 = (var_65 < var_66);
    if (var_67) {
        // return                                                                             <L 731>
        return;
    }
    // t0_loc = t0_loc / n_t0                                                                 <L 732>
    var_68 = wp::div(var_64, var_65);
    // frame_u, frame_v = math.orthogonals(t0_loc)                                            <L 733>
    orthogonals_0(var_68, var_69, var_70);
    // psi0 = float(0.0)                                                                      <L 734>
    var_72 = wp::float(var_71);
    // if flex_bending[bendingadr + 1 + 9] < 0.0:                                             <L 735>
    var_74 = wp::add(var_38, var_73);
    var_76 = wp::add(var_74, var_75);
    var_77 = wp::address(var_flex_bending, var_76);
    var_81 = wp::load(var_77, var_flex_bending, var_80);
    var_79 = (var_81 < var_78);
    if (var_79) {
        // psi0 = 0.5 * wp.pi                                                                 <L 736>
        var_84 = wp::mul(var_82, var_83);
    }
    var_85 = wp::where(var_79, var_84, var_72);
    // c0 = wp.cos(psi0)                                                                      <L 737>
    var_86 = wp::cos(var_85);
    // s0 = wp.sin(psi0)                                                                      <L 738>
    var_87 = wp::sin(var_85);
    // u0_loc = c0 * frame_u + s0 * frame_v                                                   <L 739>
    var_88 = wp::mul(var_86, var_69);
    var_89 = wp::mul(var_87, var_70);
    var_90 = wp::add(var_88, var_89);
    // v0_loc = -s0 * frame_u + c0 * frame_v                                                  <L 740>
    var_91 = wp::neg(var_87);
    var_92 = wp::mul(var_91, var_69);
    var_93 = wp::mul(var_86, var_70);
    var_94 = wp::add(var_92, var_93);
    // t_ref = R0 @ t0_loc                                                                    <L 741>
    var_95 = wp::mul(var_53, var_68);
    // u_ref = R0 @ u0_loc                                                                    <L 742>
    var_96 = wp::mul(var_53, var_90);
    // v_prev = R0 @ v0_loc                                                                   <L 743>
    var_97 = wp::mul(var_53, var_94);
    // flex_rod_frame0_loc_out[worldid, f, 0] = t0_loc                                        <L 744>
    wp::array_store(var_flex_rod_frame0_loc_out, var_0, var_1, var_98, var_68);
    // flex_rod_frame0_loc_out[worldid, f, 1] = u0_loc                                        <L 745>
    wp::array_store(var_flex_rod_frame0_loc_out, var_0, var_1, var_99, var_90);
    // flex_rod_frame0_ref_out[worldid, f, 0] = t_ref                                         <L 746>
    wp::array_store(var_flex_rod_frame0_ref_out, var_0, var_1, var_100, var_95);
    // flex_rod_frame0_ref_out[worldid, f, 1] = u_ref                                         <L 747>
    wp::array_store(var_flex_rod_frame0_ref_out, var_0, var_1, var_101, var_96);
    // tail_clamped = flex_rod_tail_clamped[f]                                                <L 750>
    var_102 = wp::address(var_flex_rod_tail_clamped, var_1);
    var_105 = wp::load(var_102, var_flex_rod_tail_clamped, var_104);
    var_103 = wp::copy(var_105);
    // need_ref_chain = tail_clamped                                                          <L 751>
    var_106 = wp::copy(var_103);
    // for h in range(nhinge):                                                                <L 752>
    var_107 = wp::range(var_13);
    start_for_4:;
        if (iter_cmp(var_107) == 0) goto end_for_4;
        var_108 = wp::iter_next(var_107);
        // if flex_bending[bendingadr + 1 + ROD_HINGE_SIZE * h + 6] > 0.0:                    <L 753>
        var_110 = wp::add(var_38, var_109);
        var_112 = wp::mul(var_111, var_108);
        var_113 = wp::add(var_110, var_112);
        var_115 = wp::add(var_113, var_114);
        var_116 = wp::address(var_flex_bending, var_115);
        var_120 = wp::load(var_116, var_flex_bending, var_119);
        var_118 = (var_120 > var_117);
        if (var_118) {
            // need_ref_chain = True                                                          <L 754>
        }
        var_122 = wp::where(var_118, var_121, var_106);
        wp::assign(var_106, var_122);
        goto start_for_4;
    end_for_4:;
    // if need_ref_chain:                                                                     <L 755>
    var_123 = wp::copy(var_106);
    if (var_123) {
        // for h in range(nhinge):                                                            <L 756>
        var_124 = wp::range(var_13);
        start_for_6:;
            if (iter_cmp(var_124) == 0) goto end_for_6;
            var_125 = wp::iter_next(var_124);
            // xb = _rod_vert_pos0(                                                           <L 757>
            // body_parentid, body_pos, body_quat, flex_vertbodyid, flex_vert, worldid, va + flex_rodedge_vert[eadr + h + 1][1]       <L 758>
            var_126 = wp::add(var_34, var_125);
            var_128 = wp::add(var_126, var_127);
            var_129 = wp::address(var_flex_rodedge_vert, var_128);
            var_133 = wp::load(var_129, var_flex_rodedge_vert, var_132);
            var_131 = wp::extract(var_133, var_130);
            var_134 = wp::add(var_30, var_131);
            var_135 = _rod_vert_pos0_0(var_body_parentid, var_body_pos, var_body_quat, var_flex_vertbodyid, var_flex_vert, var_0, var_134);
            // if hadr >= 0 and flex_bending[bendingadr + 1 + ROD_HINGE_SIZE * h + 6] > 0.0:       <L 760>
            var_138 = (var_19 >= var_137);
            var_136 = var_138;
            if (var_136) {
                var_140 = wp::add(var_38, var_139);
                var_141 = wp::mul(var_111, var_125);
                var_142 = wp::add(var_140, var_141);
                var_144 = wp::add(var_142, var_143);
                var_145 = wp::address(var_flex_bending, var_144);
                var_149 = wp::load(var_145, var_flex_bending, var_148);
                var_147 = (var_149 > var_146);
                var_136 = var_136 && var_147;
            }
            if (var_136) {
                // e0 = xv - xa                                                               <L 761>
                var_150 = wp::sub(var_61, var_57);
                // e1 = xb - xv                                                               <L 762>
                var_151 = wp::sub(var_135, var_61);
                // l0 = wp.length(e0)                                                         <L 763>
                var_152 = wp::length(var_150);
                // l1 = wp.length(e1)                                                         <L 764>
                var_153 = wp::length(var_151);
                // denom = l0 * l1 + wp.dot(e0, e1)                                           <L 765>
                var_154 = wp::mul(var_152, var_153);
                var_155 = wp::dot(var_150, var_151);
                var_156 = wp::add(var_154, var_155);
                // if l0 >= MJ_MINVAL and l1 >= MJ_MINVAL and denom >= MJ_MINVAL:             <L 766>
                var_158 = (var_152 >= var_66);
                var_157 = var_158;
                if (var_157) {
                    var_159 = (var_153 >= var_66);
                    var_157 = var_157 && var_159;
                }
                if (var_157) {
                    var_160 = (var_156 >= var_66);
                    var_157 = var_157 && var_160;
                }
                if (var_157) {
                    // kb = (2.0 / denom) * wp.cross(e0, e1)                                  <L 767>
                    var_162 = wp::div(var_161, var_156);
                    var_163 = wp::cross(var_150, var_151);
                    var_164 = wp::mul(var_162, var_163);
                    // flex_rodhinge_om0_out[worldid, hadr + h] = wp.vec2(wp.dot(kb, u_ref), wp.dot(kb, v_prev))       <L 768>
                    var_165 = wp::dot(var_164, var_96);
                    var_166 = wp::dot(var_164, var_97);
                    var_167 = wp::vec_t<2, wp::float32>(var_165, var_166);
                    var_168 = wp::add(var_19, var_125);
                    wp::array_store(var_flex_rodhinge_om0_out, var_0, var_168, var_167);
                }
            }
            // t_next = xb - xv                                                               <L 769>
            var_169 = wp::sub(var_135, var_61);
            // n_next = wp.length(t_next)                                                     <L 770>
            var_170 = wp::length(var_169);
            // if n_next < MJ_MINVAL:                                                         <L 771>
            var_171 = (var_170 < var_66);
            if (var_171) {
                // return                                                                     <L 772>
                return;
            }
            // t_next = t_next / n_next                                                       <L 773>
            var_172 = wp::div(var_169, var_170);
            // ok_pt, u_next, v_next = support.rod_parallel_transport(t_ref, t_next, u_ref)       <L 774>
            rod_parallel_transport_0(var_95, var_172, var_96, var_173, var_174, var_175);
            // if not ok_pt:                                                                  <L 775>
            var_176 = wp::unot(var_173);
            if (var_176) {
                // return                                                                     <L 776>
                return;
            }
            // t_ref = t_next                                                                 <L 777>
            var_177 = wp::copy(var_172);
            // u_ref = u_next                                                                 <L 778>
            var_178 = wp::copy(var_174);
            // v_prev = v_next                                                                <L 779>
            var_179 = wp::copy(var_175);
            // xa = xv                                                                        <L 780>
            var_180 = wp::copy(var_61);
            // xv = xb                                                                        <L 781>
            var_181 = wp::copy(var_135);
            wp::assign(var_57, var_180);
            wp::assign(var_61, var_181);
            wp::assign(var_95, var_177);
            wp::assign(var_96, var_178);
            wp::assign(var_97, var_179);
            goto start_for_6;
        end_for_6:;
        // if tail_clamped:                                                                   <L 784>
        var_182 = wp::copy(var_103);
        if (var_182) {
            // _pT, qT = _rod_body_pose0(                                                     <L 785>
            // body_parentid, body_pos, body_quat, worldid, flex_vertbodyid[va + flex_rodedge_vert[eadr + nhinge][1]]       <L 786>
            var_183 = wp::add(var_34, var_13);
            var_184 = wp::address(var_flex_rodedge_vert, var_183);
            var_188 = wp::load(var_184, var_flex_rodedge_vert, var_187);
            var_186 = wp::extract(var_188, var_185);
            var_189 = wp::add(var_30, var_186);
            var_190 = wp::address(var_flex_vertbodyid, var_189);
            var_194 = wp::load(var_190, var_flex_vertbodyid, var_193);
            _rod_body_pose0_0(var_body_parentid, var_body_pos, var_body_quat, var_0, var_194, var_191, var_192);
            // RT = math.quat_to_mat(qT)                                                      <L 788>
            var_195 = quat_to_mat_0(var_192);
            // flex_rod_tail_loc_out[worldid, f, 0] = wp.transpose(RT) @ t_ref                <L 789>
            var_196 = wp::transpose(var_195);
            var_197 = wp::mul(var_196, var_95);
            wp::array_store(var_flex_rod_tail_loc_out, var_0, var_1, var_198, var_197);
            // flex_rod_tail_loc_out[worldid, f, 1] = wp.transpose(RT) @ u_ref                <L 790>
            var_199 = wp::transpose(var_195);
            var_200 = wp::mul(var_199, var_96);
            wp::array_store(var_flex_rod_tail_loc_out, var_0, var_1, var_201, var_200);
        }
    }
    var_202 = wp::where(var_123, var_125, var_108);
    // flex_rod_ref_ok_out[worldid, f] = True                                                 <L 792>
    wp::array_store(var_flex_rod_ref_ok_out, var_0, var_1, var_203);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _flex_rod_ref_faa31510_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_rod_ref_faa31510 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _flex_rod_ref_faa31510_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _flex_rod_ref_faa31510_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _flex_rod_ref_faa31510_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_rod_ref_faa31510 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _flex_rod_ref_faa31510_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _flex_rod_ref_faa31510_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_rod_ref_faa31510 *_wp_args)
{
    _flex_rod_ref_faa31510_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__solve_LD_sparse_diag_fbf8d13a {
    wp::array_t<wp::int32> qLD_block_adr;
    wp::array_t<wp::float32> D_in;
    wp::array_t<wp::float32> x_in;
    wp::array_t<wp::float32> x_out;
};


template <bool wp_linear_contiguous>
static void _solve_LD_sparse_diag_fbf8d13a_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__solve_LD_sparse_diag_fbf8d13a *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_qLD_block_adr = _wp_args->qLD_block_adr;
    wp::array_t<wp::float32> var_D_in = _wp_args->D_in;
    wp::array_t<wp::float32> var_x_in = _wp_args->x_in;
    wp::array_t<wp::float32> var_x_out = _wp_args->x_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    //---------
    // forward
    // def _solve_LD_sparse_diag(                                                             <L 3928>
    // worldid, dofid = wp.tid()                                                              <L 3937>
    builtin_tid2d(var_0, var_1);
    // _solve_LD_sparse_diag_fn(qLD_block_adr, D_in, x_in, worldid, dofid, x_out)             <L 3938>
    _solve_LD_sparse_diag_fn_0(var_qLD_block_adr, var_D_in, var_x_in, var_0, var_1, var_x_out);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _solve_LD_sparse_diag_fbf8d13a_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__solve_LD_sparse_diag_fbf8d13a *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _solve_LD_sparse_diag_fbf8d13a_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _solve_LD_sparse_diag_fbf8d13a_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _solve_LD_sparse_diag_fbf8d13a_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__solve_LD_sparse_diag_fbf8d13a *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _solve_LD_sparse_diag_fbf8d13a_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _solve_LD_sparse_diag_fbf8d13a_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__solve_LD_sparse_diag_fbf8d13a *_wp_args)
{
    _solve_LD_sparse_diag_fbf8d13a_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__cacc_branch_ffe1d6c4 {
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::int32> body_dofnum;
    wp::array_t<wp::int32> body_dofadr;
    wp::array_t<wp::int32> body_branches;
    wp::array_t<wp::int32> body_branch_start;
    wp::array_t<wp::float32> qvel_in;
    wp::array_t<wp::float32> qacc_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_dot_in;
    bool flg_acc;
    wp::array_t<wp::vec_t<6, wp::float32>> cacc_out;
};


template <bool wp_linear_contiguous>
static void _cacc_branch_ffe1d6c4_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__cacc_branch_ffe1d6c4 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::int32> var_body_dofnum = _wp_args->body_dofnum;
    wp::array_t<wp::int32> var_body_dofadr = _wp_args->body_dofadr;
    wp::array_t<wp::int32> var_body_branches = _wp_args->body_branches;
    wp::array_t<wp::int32> var_body_branch_start = _wp_args->body_branch_start;
    wp::array_t<wp::float32> var_qvel_in = _wp_args->qvel_in;
    wp::array_t<wp::float32> var_qacc_in = _wp_args->qacc_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_dot_in = _wp_args->cdof_dot_in;
    bool var_flg_acc = _wp_args->flg_acc;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cacc_out = _wp_args->cacc_out;
    //---------
    // primal vars
    wp::int32 var_0;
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
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::vec_t<6, wp::float32>* var_20;
    wp::vec_t<6, wp::float32> var_21;
    const wp::int32 var_22 = 2;
    wp::vec_t<6, wp::float32> var_23;
    wp::range_t var_24;
    wp::int32 var_25;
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
    wp::range_t var_38;
    wp::int32 var_39;
    wp::int32 var_40;
    wp::vec_t<6, wp::float32>* var_41;
    wp::int32 var_42;
    wp::float32* var_43;
    wp::vec_t<6, wp::float32> var_44;
    const wp::int32 var_45 = 2;
    wp::vec_t<6, wp::float32> var_46;
    const wp::int32 var_47 = 2;
    wp::float32 var_48;
    wp::vec_t<6, wp::float32> var_49;
    bool var_50;
    wp::int32 var_51;
    wp::vec_t<6, wp::float32>* var_52;
    wp::int32 var_53;
    wp::float32* var_54;
    wp::vec_t<6, wp::float32> var_55;
    const wp::int32 var_56 = 2;
    wp::vec_t<6, wp::float32> var_57;
    const wp::int32 var_58 = 2;
    wp::float32 var_59;
    wp::vec_t<6, wp::float32> var_60;
    wp::vec_t<6, wp::float32> var_61;
    //---------
    // forward
    // def _cacc_branch(                                                                      <L 1698>
    // worldid, branchid = wp.tid()                                                           <L 1715>
    builtin_tid2d(var_0, var_1);
    // start = body_branch_start[branchid]                                                    <L 1717>
    var_2 = wp::address(var_body_branch_start, var_1);
    var_5 = wp::load(var_2, var_body_branch_start, var_4);
    var_3 = wp::copy(var_5);
    // end = body_branch_start[branchid + 1]                                                  <L 1718>
    var_7 = wp::add(var_1, var_6);
    var_8 = wp::address(var_body_branch_start, var_7);
    var_11 = wp::load(var_8, var_body_branch_start, var_10);
    var_9 = wp::copy(var_11);
    // bodyid = body_branches[start]                                                          <L 1720>
    var_12 = wp::address(var_body_branches, var_3);
    var_15 = wp::load(var_12, var_body_branches, var_14);
    var_13 = wp::copy(var_15);
    // pid = body_parentid[bodyid]                                                            <L 1721>
    var_16 = wp::address(var_body_parentid, var_13);
    var_19 = wp::load(var_16, var_body_parentid, var_18);
    var_17 = wp::copy(var_19);
    // local_cacc = cacc_out[worldid, pid]                                                    <L 1722>
    var_20 = wp::address(var_cacc_out, var_0, var_17);
    var_23 = wp::load(var_20, var_cacc_out, var_22);
    var_21 = wp::copy(var_23);
    // for i in range(start, end):                                                            <L 1723>
    var_24 = wp::range(var_3, var_9);
    start_for_0:;
        if (iter_cmp(var_24) == 0) goto end_for_0;
        var_25 = wp::iter_next(var_24);
        // bodyid = body_branches[i]                                                          <L 1724>
        var_26 = wp::address(var_body_branches, var_25);
        var_29 = wp::load(var_26, var_body_branches, var_28);
        var_27 = wp::copy(var_29);
        // dofnum = body_dofnum[bodyid]                                                       <L 1725>
        var_30 = wp::address(var_body_dofnum, var_27);
        var_33 = wp::load(var_30, var_body_dofnum, var_32);
        var_31 = wp::copy(var_33);
        // dofadr = body_dofadr[bodyid]                                                       <L 1726>
        var_34 = wp::address(var_body_dofadr, var_27);
        var_37 = wp::load(var_34, var_body_dofadr, var_36);
        var_35 = wp::copy(var_37);
        // for j in range(dofnum):                                                            <L 1727>
        var_38 = wp::range(var_31);
        start_for_2:;
            if (iter_cmp(var_38) == 0) goto end_for_2;
            var_39 = wp::iter_next(var_38);
            // local_cacc += cdof_dot_in[worldid, dofadr + j] * qvel_in[worldid, dofadr + j]       <L 1728>
            var_40 = wp::add(var_35, var_39);
            var_41 = wp::address(var_cdof_dot_in, var_0, var_40);
            var_42 = wp::add(var_35, var_39);
            var_43 = wp::address(var_qvel_in, var_0, var_42);
            var_46 = wp::load(var_41, var_cdof_dot_in, var_45);
            var_48 = wp::load(var_43, var_qvel_in, var_47);
            var_44 = wp::mul(var_46, var_48);
            var_49 = wp::add(var_21, var_44);
            // if flg_acc:                                                                    <L 1729>
            var_50 = wp::copy(var_flg_acc);
            if (var_50) {
                // local_cacc += cdof_in[worldid, dofadr + j] * qacc_in[worldid, dofadr + j]       <L 1730>
                var_51 = wp::add(var_35, var_39);
                var_52 = wp::address(var_cdof_in, var_0, var_51);
                var_53 = wp::add(var_35, var_39);
                var_54 = wp::address(var_qacc_in, var_0, var_53);
                var_57 = wp::load(var_52, var_cdof_in, var_56);
                var_59 = wp::load(var_54, var_qacc_in, var_58);
                var_55 = wp::mul(var_57, var_59);
                var_60 = wp::add(var_49, var_55);
            }
            var_61 = wp::where(var_50, var_60, var_49);
            wp::assign(var_21, var_61);
            goto start_for_2;
        end_for_2:;
        // cacc_out[worldid, bodyid] = local_cacc                                             <L 1731>
        wp::array_store(var_cacc_out, var_0, var_27, var_21);
        wp::assign(var_13, var_27);
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _cacc_branch_ffe1d6c4_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__cacc_branch_ffe1d6c4 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _cacc_branch_ffe1d6c4_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _cacc_branch_ffe1d6c4_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _cacc_branch_ffe1d6c4_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__cacc_branch_ffe1d6c4 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _cacc_branch_ffe1d6c4_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _cacc_branch_ffe1d6c4_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__cacc_branch_ffe1d6c4 *_wp_args)
{
    _cacc_branch_ffe1d6c4_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


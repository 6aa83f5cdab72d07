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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:57
static wp::vec_t<3, wp::float32> geom_semiaxes_0(
    wp::vec_t<3, wp::float32> var_size,
    wp::int32 var_geom_type)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 2;
    bool var_1;
    const wp::int32 var_2 = 0;
    wp::float32 var_3;
    wp::vec_t<3, wp::float32> var_4;
    const wp::int32 var_5 = 3;
    bool var_6;
    const wp::int32 var_7 = 0;
    wp::float32 var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::vec_t<3, wp::float32> var_12;
    const wp::int32 var_13 = 5;
    bool var_14;
    const wp::int32 var_15 = 0;
    wp::float32 var_16;
    const wp::int32 var_17 = 1;
    wp::float32 var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    //---------
    // forward
    // def geom_semiaxes(size: wp.vec3, geom_type: int) -> wp.vec3:  # kernel_analyzer: ignore       <L 58>
    // if geom_type == GeomType.SPHERE:                                                       <L 59>
    var_1 = (var_geom_type == var_0);
    if (var_1) {
        // r = size[0]                                                                        <L 60>
        var_3 = wp::extract(var_size, var_2);
        // return wp.vec3(r, r, r)                                                            <L 61>
        var_4 = wp::vec_t<3, wp::float32>(var_3, var_3, var_3);
        return var_4;
    }
    // if geom_type == GeomType.CAPSULE:                                                      <L 63>
    var_6 = (var_geom_type == var_5);
    if (var_6) {
        // radius = size[0]                                                                   <L 64>
        var_8 = wp::extract(var_size, var_7);
        // half_length = size[1]                                                              <L 65>
        var_10 = wp::extract(var_size, var_9);
        // return wp.vec3(radius, radius, half_length + radius)                               <L 66>
        var_11 = wp::add(var_10, var_8);
        var_12 = wp::vec_t<3, wp::float32>(var_8, var_8, var_11);
        return var_12;
    }
    // if geom_type == GeomType.CYLINDER:                                                     <L 68>
    var_14 = (var_geom_type == var_13);
    if (var_14) {
        // radius = size[0]                                                                   <L 69>
        var_16 = wp::extract(var_size, var_15);
        // half_length = size[1]                                                              <L 70>
        var_18 = wp::extract(var_size, var_17);
        // return wp.vec3(radius, radius, half_length)                                        <L 71>
        var_19 = wp::vec_t<3, wp::float32>(var_16, var_16, var_18);
        return var_19;
    }
    var_20 = wp::where(var_14, var_16, var_8);
    var_21 = wp::where(var_14, var_18, var_10);
    // return size                                                                            <L 74>
    return var_size;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:46
static wp::float32 _pow2_0(
    wp::float32 var_val)
{
    //---------
    // primal vars
    wp::float32 var_0;
    //---------
    // forward
    // def _pow2(val: float) -> float:                                                        <L 47>
    // return val * val                                                                       <L 48>
    var_0 = wp::mul(var_val, var_val);
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:51
static wp::float32 _pow4_0(
    wp::float32 var_val)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    //---------
    // forward
    // def _pow4(val: float) -> float:                                                        <L 52>
    // sq = val * val                                                                         <L 53>
    var_0 = wp::mul(var_val, var_val);
    // return sq * sq                                                                         <L 54>
    var_1 = wp::mul(var_0, var_0);
    return var_1;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:77
static wp::float32 ellipsoid_max_moment_0(
    wp::vec_t<3, wp::float32> var_size,
    wp::int32 var_dir)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    const wp::int32 var_3 = 3;
    wp::int32 var_4;
    wp::float32 var_5;
    const wp::int32 var_6 = 2;
    wp::int32 var_7;
    const wp::int32 var_8 = 3;
    wp::int32 var_9;
    wp::float32 var_10;
    const wp::float32 var_11 = 1.6755160819145563;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    //---------
    // forward
    // def ellipsoid_max_moment(size: wp.vec3, dir: int) -> float:                            <L 78>
    // d0 = size[dir]                                                                         <L 79>
    var_0 = wp::extract(var_size, var_dir);
    // d1 = size[(dir + 1) % 3]                                                               <L 80>
    var_2 = wp::add(var_dir, var_1);
    var_4 = wp::mod(var_2, var_3);
    var_5 = wp::extract(var_size, var_4);
    // d2 = size[(dir + 2) % 3]                                                               <L 81>
    var_7 = wp::add(var_dir, var_6);
    var_9 = wp::mod(var_7, var_8);
    var_10 = wp::extract(var_size, var_9);
    // return wp.static(8.0 / 15.0 * wp.pi) * d0 * _pow4(wp.max(d1, d2))                      <L 82>
    var_12 = wp::mul(var_11, var_0);
    var_13 = wp::max(var_5, var_10);
    var_14 = _pow4_0(var_13);
    var_15 = wp::mul(var_12, var_14);
    return var_15;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4602
static wp::float32 _flex_vert_mass_0(
    wp::array_t<wp::int32> var_body_weldid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_M_rownnz,
    wp::array_t<wp::int32> var_M_rowadr,
    wp::array_t<wp::float32> var_M_in,
    wp::int32 var_worldid,
    wp::int32 var_gv)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    const wp::int32 var_5 = 1;
    wp::int32 var_6;
    wp::int32* var_7;
    const wp::int32 var_8 = 3;
    bool var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    const wp::float32 var_12 = 0.0;
    wp::float32 var_13;
    wp::int32* var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    wp::int32* var_18;
    wp::int32* var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    const wp::int32 var_25 = 1;
    wp::int32 var_26;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 2;
    wp::float32 var_30;
    //---------
    // forward
    // def _flex_vert_mass(                                                                   <L 4603>
    // b = body_weldid[flex_vertbodyid[gv]]                                                   <L 4617>
    var_0 = wp::address(var_flex_vertbodyid, var_gv);
    var_2 = wp::load(var_0, var_flex_vertbodyid, var_1);
    var_3 = wp::address(var_body_weldid, var_2);
    var_6 = wp::load(var_3, var_body_weldid, var_5);
    var_4 = wp::copy(var_6);
    // if body_dofnum[b] != 3:                                                                <L 4618>
    var_7 = wp::address(var_body_dofnum, var_4);
    var_11 = wp::load(var_7, var_body_dofnum, var_10);
    var_9 = (var_11 != var_8);
    if (var_9) {
        // return float(0.0)                                                                  <L 4619>
        var_13 = wp::float(var_12);
        return var_13;
    }
    // da = body_dofadr[b]                                                                    <L 4620>
    var_14 = wp::address(var_body_dofadr, var_4);
    var_17 = wp::load(var_14, var_body_dofadr, var_16);
    var_15 = wp::copy(var_17);
    // diag_idx = M_rowadr[da] + M_rownnz[da] - 1                                             <L 4621>
    var_18 = wp::address(var_M_rowadr, var_15);
    var_19 = wp::address(var_M_rownnz, var_15);
    var_22 = wp::load(var_18, var_M_rowadr, var_21);
    var_24 = wp::load(var_19, var_M_rownnz, var_23);
    var_20 = wp::add(var_22, var_24);
    var_26 = wp::sub(var_20, var_25);
    // return M_in[worldid, diag_idx]                                                         <L 4622>
    var_27 = wp::address(var_M_in, var_worldid, var_26);
    var_30 = wp::load(var_27, var_M_in, var_29);
    var_28 = wp::copy(var_30);
    return var_28;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4625
static wp::float32 _flex_participant_mass_0(
    wp::array_t<wp::int32> var_body_weldid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_flex_dim,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<wp::int32> var_M_rownnz,
    wp::array_t<wp::int32> var_M_rowadr,
    wp::array_t<wp::float32> var_M_in,
    wp::int32 var_worldid,
    wp::int32 var_flex_id,
    wp::int32 var_elem_id,
    wp::int32 var_vert_id,
    wp::float32 var_mmin_in)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    const wp::int32 var_3 = 0;
    bool var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    const wp::int32 var_7 = 1;
    wp::int32 var_8;
    wp::float32 var_9;
    bool var_10;
    const wp::float32 var_11 = 0.0;
    bool var_12;
    bool var_13;
    const wp::float32 var_14 = 0.0;
    bool var_15;
    bool var_16;
    wp::float32 var_17;
    wp::float32 var_18;
    const wp::int32 var_19 = 0;
    bool var_20;
    wp::int32* var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    const wp::int32 var_25 = 1;
    wp::int32 var_26;
    wp::int32* var_27;
    wp::int32 var_28;
    wp::int32 var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::range_t var_32;
    wp::int32 var_33;
    wp::int32* var_34;
    wp::int32 var_35;
    wp::int32* var_36;
    wp::int32 var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    const wp::int32 var_40 = 1;
    wp::int32 var_41;
    wp::float32 var_42;
    bool var_43;
    const wp::float32 var_44 = 0.0;
    bool var_45;
    bool var_46;
    const wp::float32 var_47 = 0.0;
    bool var_48;
    bool var_49;
    wp::float32 var_50;
    wp::float32 var_51;
    wp::float32 var_52;
    wp::int32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    //---------
    // forward
    // def _flex_participant_mass(                                                            <L 4626>
    // mmin = mmin_in                                                                         <L 4647>
    var_0 = wp::copy(var_mmin_in);
    // if flex_id >= 0:                                                                       <L 4648>
    var_2 = (var_flex_id >= var_1);
    if (var_2) {
        // if vert_id >= 0:                                                                   <L 4649>
        var_4 = (var_vert_id >= var_3);
        if (var_4) {
            // gv = flex_vertadr[flex_id] + vert_id                                           <L 4650>
            var_5 = wp::address(var_flex_vertadr, var_flex_id);
            var_8 = wp::load(var_5, var_flex_vertadr, var_7);
            var_6 = wp::add(var_8, var_vert_id);
            // mv = _flex_vert_mass(                                                          <L 4651>
            // body_weldid,                                                                   <L 4652>
            // body_dofnum,                                                                   <L 4653>
            // body_dofadr,                                                                   <L 4654>
            // flex_vertbodyid,                                                               <L 4655>
            // M_rownnz,                                                                      <L 4656>
            // M_rowadr,                                                                      <L 4657>
            // M_in,                                                                          <L 4658>
            // worldid,                                                                       <L 4659>
            // gv,                                                                            <L 4660>
            var_9 = _flex_vert_mass_0(var_body_weldid, var_body_dofnum, var_body_dofadr, var_flex_vertbodyid, var_M_rownnz, var_M_rowadr, var_M_in, var_worldid, var_6);
            // if mv > 0.0 and (mmin == 0.0 or mv < mmin):                                    <L 4662>
            var_12 = (var_9 > var_11);
            var_10 = var_12;
            if (var_10) {
                var_15 = (var_0 == var_14);
                var_13 = var_15;
                if (!var_13) {
                    var_16 = (var_9 < var_0);
                    var_13 = var_13 || var_16;
                }
                var_10 = var_10 && var_13;
            }
            if (var_10) {
                // mmin = mv                                                                  <L 4663>
                var_17 = wp::copy(var_9);
            }
            var_18 = wp::where(var_10, var_17, var_0);
        }
        else {
            // elif elem_id >= 0:                                                             <L 4664>
            var_20 = (var_elem_id >= var_19);
            if (var_20) {
                // dim = flex_dim[flex_id]                                                    <L 4665>
                var_21 = wp::address(var_flex_dim, var_flex_id);
                var_24 = wp::load(var_21, var_flex_dim, var_23);
                var_22 = wp::copy(var_24);
                // nvrt = dim + 1                                                             <L 4666>
                var_26 = wp::add(var_22, var_25);
                // base_e = flex_elemdataadr[flex_id] + nvrt * elem_id                        <L 4667>
                var_27 = wp::address(var_flex_elemdataadr, var_flex_id);
                var_28 = wp::mul(var_26, var_elem_id);
                var_31 = wp::load(var_27, var_flex_elemdataadr, var_30);
                var_29 = wp::add(var_31, var_28);
                // for j in range(nvrt):                                                      <L 4668>
                var_32 = wp::range(var_26);
                start_for_0:;
                    if (iter_cmp(var_32) == 0) goto end_for_0;
                    var_33 = wp::iter_next(var_32);
                    // gv = flex_vertadr[flex_id] + flex_elem[base_e + j]                     <L 4669>
                    var_34 = wp::address(var_flex_vertadr, var_flex_id);
                    var_35 = wp::add(var_29, var_33);
                    var_36 = wp::address(var_flex_elem, var_35);
                    var_39 = wp::load(var_34, var_flex_vertadr, var_38);
                    var_41 = wp::load(var_36, var_flex_elem, var_40);
                    var_37 = wp::add(var_39, var_41);
                    // mv = _flex_vert_mass(                                                  <L 4670>
                    // body_weldid,                                                           <L 4671>
                    // body_dofnum,                                                           <L 4672>
                    // body_dofadr,                                                           <L 4673>
                    // flex_vertbodyid,                                                       <L 4674>
                    // M_rownnz,                                                              <L 4675>
                    // M_rowadr,                                                              <L 4676>
                    // M_in,                                                                  <L 4677>
                    // worldid,                                                               <L 4678>
                    // gv,                                                                    <L 4679>
                    var_42 = _flex_vert_mass_0(var_body_weldid, var_body_dofnum, var_body_dofadr, var_flex_vertbodyid, var_M_rownnz, var_M_rowadr, var_M_in, var_worldid, var_37);
                    // if mv > 0.0 and (mmin == 0.0 or mv < mmin):                            <L 4681>
                    var_45 = (var_42 > var_44);
                    var_43 = var_45;
                    if (var_43) {
                        var_48 = (var_0 == var_47);
                        var_46 = var_48;
                        if (!var_46) {
                            var_49 = (var_42 < var_0);
                            var_46 = var_46 || var_49;
                        }
                        var_43 = var_43 && var_46;
                    }
                    if (var_43) {
                        // mmin = mv                                                          <L 4682>
                        var_50 = wp::copy(var_42);
                    }
                    var_51 = wp::where(var_43, var_50, var_0);
                    wp::assign(var_0, var_51);
                    goto start_for_0;
                end_for_0:;
            }
        }
        var_52 = wp::where(var_4, var_18, var_0);
        var_53 = wp::where(var_4, var_6, var_37);
        var_54 = wp::where(var_4, var_9, var_42);
    }
    var_55 = wp::where(var_2, var_52, var_0);
    // return mmin                                                                            <L 4683>
    return var_55;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4686
static wp::float32 _flex_contact_stiffness_0(
    wp::array_t<wp::int32> var_body_weldid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_flex_dim,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<wp::int32> var_M_rownnz,
    wp::array_t<wp::int32> var_M_rowadr,
    wp::array_t<wp::float32> var_M_in,
    wp::int32 var_worldid,
    wp::int32 var_flex0,
    wp::int32 var_flex1,
    wp::int32 var_elem0,
    wp::int32 var_elem1,
    wp::int32 var_vert0,
    wp::int32 var_vert1)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::float32 var_3 = 50000000.0;
    wp::float32 var_4;
    //---------
    // forward
    // def _flex_contact_stiffness(                                                           <L 4687>
    // mmin = _flex_participant_mass(                                                         <L 4710>
    // body_weldid,                                                                           <L 4711>
    // body_dofnum,                                                                           <L 4712>
    // body_dofadr,                                                                           <L 4713>
    // flex_dim,                                                                              <L 4714>
    // flex_vertadr,                                                                          <L 4715>
    // flex_elemdataadr,                                                                      <L 4716>
    // flex_vertbodyid,                                                                       <L 4717>
    // flex_elem,                                                                             <L 4718>
    // M_rownnz,                                                                              <L 4719>
    // M_rowadr,                                                                              <L 4720>
    // M_in,                                                                                  <L 4721>
    // worldid,                                                                               <L 4722>
    // flex0,                                                                                 <L 4723>
    // elem0,                                                                                 <L 4724>
    // vert0,                                                                                 <L 4725>
    // 0.0,                                                                                   <L 4726>
    var_1 = _flex_participant_mass_0(var_body_weldid, var_body_dofnum, var_body_dofadr, var_flex_dim, var_flex_vertadr, var_flex_elemdataadr, var_flex_vertbodyid, var_flex_elem, var_M_rownnz, var_M_rowadr, var_M_in, var_worldid, var_flex0, var_elem0, var_vert0, var_0);
    // mmin = _flex_participant_mass(                                                         <L 4728>
    // body_weldid,                                                                           <L 4729>
    // body_dofnum,                                                                           <L 4730>
    // body_dofadr,                                                                           <L 4731>
    // flex_dim,                                                                              <L 4732>
    // flex_vertadr,                                                                          <L 4733>
    // flex_elemdataadr,                                                                      <L 4734>
    // flex_vertbodyid,                                                                       <L 4735>
    // flex_elem,                                                                             <L 4736>
    // M_rownnz,                                                                              <L 4737>
    // M_rowadr,                                                                              <L 4738>
    // M_in,                                                                                  <L 4739>
    // worldid,                                                                               <L 4740>
    // flex1,                                                                                 <L 4741>
    // elem1,                                                                                 <L 4742>
    // vert1,                                                                                 <L 4743>
    // mmin,                                                                                  <L 4744>
    var_2 = _flex_participant_mass_0(var_body_weldid, var_body_dofnum, var_body_dofadr, var_flex_dim, var_flex_vertadr, var_flex_elemdataadr, var_flex_vertbodyid, var_flex_elem, var_M_rownnz, var_M_rowadr, var_M_in, var_worldid, var_flex1, var_elem1, var_vert1, var_1);
    // return 5.0e7 * mmin                                                                    <L 4748>
    var_4 = wp::mul(var_3, var_2);
    return var_4;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4751
static wp::int32 _add_con_dof_0(
    wp::int32 var_max_dof,
    wp::int32 var_cid,
    wp::int32 var_dof,
    wp::float32 var_val,
    wp::int32 var_nnz,
    wp::array_t<wp::int32> var_efm_con_dof_out,
    wp::array_t<wp::float32> var_efm_con_val_out)
{
    //---------
    // primal vars
    wp::range_t var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    wp::float32 var_6;
    bool var_7;
    const wp::str var_8 = "Warning: efm_con_max_dof overflow (%d >= %d)\n";
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    //---------
    // forward
    // def _add_con_dof(                                                                      <L 4752>
    // for idx in range(nnz):                                                                 <L 4763>
    var_0 = wp::range(var_nnz);
    start_for_0:;
        if (iter_cmp(var_0) == 0) goto end_for_0;
        var_1 = wp::iter_next(var_0);
        // if efm_con_dof_out[cid, idx] == dof:                                               <L 4764>
        var_2 = wp::address(var_efm_con_dof_out, var_cid, var_1);
        var_5 = wp::load(var_2, var_efm_con_dof_out, var_4);
        var_3 = (var_5 == var_dof);
        if (var_3) {
            // efm_con_val_out[cid, idx] += val                                               <L 4765>
            var_6 = wp::atomic_add(var_efm_con_val_out, var_cid, var_1, var_val);
            // return nnz                                                                     <L 4766>
            return var_nnz;
        }
        goto start_for_0;
    end_for_0:;
    // if nnz >= max_dof:                                                                     <L 4767>
    var_7 = (var_nnz >= var_max_dof);
    if (var_7) {
        // wp.printf("Warning: efm_con_max_dof overflow (%d >= %d)\n", nnz, max_dof)          <L 4768>
        printf(var_8, var_nnz, var_max_dof);
        // return nnz                                                                         <L 4769>
        return var_nnz;
    }
    // efm_con_dof_out[cid, nnz] = dof                                                        <L 4770>
    wp::array_store(var_efm_con_dof_out, var_cid, var_nnz, var_dof);
    // efm_con_val_out[cid, nnz] = val                                                        <L 4771>
    wp::array_store(var_efm_con_val_out, var_cid, var_nnz, var_val);
    // return nnz + 1                                                                         <L 4772>
    var_10 = wp::add(var_nnz, var_9);
    return var_10;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_primitive_core.py:1606
static wp::vec_t<3, wp::float32> tri_weights_0(
    wp::vec_t<3, wp::float32> var_p,
    wp::vec_t<3, wp::float32> var_a,
    wp::vec_t<3, wp::float32> var_b,
    wp::vec_t<3, wp::float32> var_c)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    bool var_11;
    const wp::float32 var_12 = 0.0;
    bool var_13;
    const wp::float32 var_14 = 0.0;
    bool var_15;
    const wp::float32 var_16 = 1.0;
    const wp::float32 var_17 = 0.0;
    const wp::float32 var_18 = 0.0;
    wp::vec_t<3, wp::float32> var_19;
    bool var_20;
    const wp::float32 var_21 = 0.0;
    bool var_22;
    bool var_23;
    const wp::float32 var_24 = 0.0;
    const wp::float32 var_25 = 1.0;
    const wp::float32 var_26 = 0.0;
    wp::vec_t<3, wp::float32> var_27;
    bool var_28;
    const wp::float32 var_29 = 0.0;
    bool var_30;
    bool var_31;
    const wp::float32 var_32 = 0.0;
    const wp::float32 var_33 = 0.0;
    const wp::float32 var_34 = 1.0;
    wp::vec_t<3, wp::float32> var_35;
    wp::float32 var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    wp::float32 var_40;
    wp::float32 var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    wp::float32 var_44;
    bool var_45;
    const wp::float32 var_46 = 0.0;
    bool var_47;
    const wp::float32 var_48 = 0.0;
    bool var_49;
    const wp::float32 var_50 = 0.0;
    bool var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    const wp::float32 var_54 = 1.0;
    wp::float32 var_55;
    const wp::float32 var_56 = 0.0;
    wp::vec_t<3, wp::float32> var_57;
    bool var_58;
    const wp::float32 var_59 = 0.0;
    bool var_60;
    const wp::float32 var_61 = 0.0;
    bool var_62;
    const wp::float32 var_63 = 0.0;
    bool var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    const wp::float32 var_67 = 1.0;
    wp::float32 var_68;
    const wp::float32 var_69 = 0.0;
    wp::vec_t<3, wp::float32> var_70;
    wp::float32 var_71;
    bool var_72;
    const wp::float32 var_73 = 0.0;
    bool var_74;
    wp::float32 var_75;
    const wp::float32 var_76 = 0.0;
    bool var_77;
    wp::float32 var_78;
    const wp::float32 var_79 = 0.0;
    bool var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32 var_84;
    wp::float32 var_85;
    const wp::float32 var_86 = 0.0;
    const wp::float32 var_87 = 1.0;
    wp::float32 var_88;
    wp::vec_t<3, wp::float32> var_89;
    wp::float32 var_90;
    const wp::float32 var_91 = 1.0;
    wp::float32 var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    const wp::float32 var_97 = 1.0;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::vec_t<3, wp::float32> var_100;
    //---------
    // forward
    // def tri_weights(p: wp.vec3, a: wp.vec3, b: wp.vec3, c: wp.vec3) -> wp.vec3:            <L 1607>
    // ab = b - a                                                                             <L 1622>
    var_0 = wp::sub(var_b, var_a);
    // ac = c - a                                                                             <L 1623>
    var_1 = wp::sub(var_c, var_a);
    // ap = p - a                                                                             <L 1624>
    var_2 = wp::sub(var_p, var_a);
    // bp = p - b                                                                             <L 1625>
    var_3 = wp::sub(var_p, var_b);
    // cp = p - c                                                                             <L 1626>
    var_4 = wp::sub(var_p, var_c);
    // dot1 = wp.dot(ab, ap)                                                                  <L 1628>
    var_5 = wp::dot(var_0, var_2);
    // dot2 = wp.dot(ac, ap)                                                                  <L 1629>
    var_6 = wp::dot(var_1, var_2);
    // dot3 = wp.dot(ab, bp)                                                                  <L 1630>
    var_7 = wp::dot(var_0, var_3);
    // dot4 = wp.dot(ac, bp)                                                                  <L 1631>
    var_8 = wp::dot(var_1, var_3);
    // dot5 = wp.dot(ab, cp)                                                                  <L 1632>
    var_9 = wp::dot(var_0, var_4);
    // dot6 = wp.dot(ac, cp)                                                                  <L 1633>
    var_10 = wp::dot(var_1, var_4);
    // if dot1 <= 0.0 and dot2 <= 0.0:                                                        <L 1636>
    var_13 = (var_5 <= var_12);
    var_11 = var_13;
    if (var_11) {
        var_15 = (var_6 <= var_14);
        var_11 = var_11 && var_15;
    }
    if (var_11) {
        // return wp.vec3(1.0, 0.0, 0.0)                                                      <L 1637>
        var_19 = wp::vec_t<3, wp::float32>(var_16, var_17, var_18);
        return var_19;
    }
    // if dot3 >= 0.0 and dot4 <= dot3:                                                       <L 1640>
    var_22 = (var_7 >= var_21);
    var_20 = var_22;
    if (var_20) {
        var_23 = (var_8 <= var_7);
        var_20 = var_20 && var_23;
    }
    if (var_20) {
        // return wp.vec3(0.0, 1.0, 0.0)                                                      <L 1641>
        var_27 = wp::vec_t<3, wp::float32>(var_24, var_25, var_26);
        return var_27;
    }
    // if dot6 >= 0.0 and dot5 <= dot6:                                                       <L 1644>
    var_30 = (var_10 >= var_29);
    var_28 = var_30;
    if (var_28) {
        var_31 = (var_9 <= var_10);
        var_28 = var_28 && var_31;
    }
    if (var_28) {
        // return wp.vec3(0.0, 0.0, 1.0)                                                      <L 1645>
        var_35 = wp::vec_t<3, wp::float32>(var_32, var_33, var_34);
        return var_35;
    }
    // va = dot3 * dot6 - dot5 * dot4                                                         <L 1648>
    var_36 = wp::mul(var_7, var_10);
    var_37 = wp::mul(var_9, var_8);
    var_38 = wp::sub(var_36, var_37);
    // vb = dot5 * dot2 - dot1 * dot6                                                         <L 1649>
    var_39 = wp::mul(var_9, var_6);
    var_40 = wp::mul(var_5, var_10);
    var_41 = wp::sub(var_39, var_40);
    // vc = dot1 * dot4 - dot3 * dot2                                                         <L 1650>
    var_42 = wp::mul(var_5, var_8);
    var_43 = wp::mul(var_7, var_6);
    var_44 = wp::sub(var_42, var_43);
    // if vc <= 0.0 and dot1 >= 0.0 and dot3 <= 0.0:                                          <L 1653>
    var_47 = (var_44 <= var_46);
    var_45 = var_47;
    if (var_45) {
        var_49 = (var_5 >= var_48);
        var_45 = var_45 && var_49;
    }
    if (var_45) {
        var_51 = (var_7 <= var_50);
        var_45 = var_45 && var_51;
    }
    if (var_45) {
        // t = dot1 / (dot1 - dot3)                                                           <L 1654>
        var_52 = wp::sub(var_5, var_7);
        var_53 = wp::div(var_5, var_52);
        // return wp.vec3(1.0 - t, t, 0.0)                                                    <L 1655>
        var_55 = wp::sub(var_54, var_53);
        var_57 = wp::vec_t<3, wp::float32>(var_55, var_53, var_56);
        return var_57;
    }
    // if vb <= 0.0 and dot2 >= 0.0 and dot6 <= 0.0:                                          <L 1658>
    var_60 = (var_41 <= var_59);
    var_58 = var_60;
    if (var_58) {
        var_62 = (var_6 >= var_61);
        var_58 = var_58 && var_62;
    }
    if (var_58) {
        var_64 = (var_10 <= var_63);
        var_58 = var_58 && var_64;
    }
    if (var_58) {
        // t = dot2 / (dot2 - dot6)                                                           <L 1659>
        var_65 = wp::sub(var_6, var_10);
        var_66 = wp::div(var_6, var_65);
        // return wp.vec3(1.0 - t, 0.0, t)                                                    <L 1660>
        var_68 = wp::sub(var_67, var_66);
        var_70 = wp::vec_t<3, wp::float32>(var_68, var_69, var_66);
        return var_70;
    }
    var_71 = wp::where(var_58, var_66, var_53);
    // if va <= 0.0 and (dot4 - dot3) >= 0.0 and (dot5 - dot6) >= 0.0:                        <L 1663>
    var_74 = (var_38 <= var_73);
    var_72 = var_74;
    if (var_72) {
        var_75 = wp::sub(var_8, var_7);
        var_77 = (var_75 >= var_76);
        var_72 = var_72 && var_77;
    }
    if (var_72) {
        var_78 = wp::sub(var_9, var_10);
        var_80 = (var_78 >= var_79);
        var_72 = var_72 && var_80;
    }
    if (var_72) {
        // t = (dot4 - dot3) / ((dot4 - dot3) + (dot5 - dot6))                                <L 1664>
        var_81 = wp::sub(var_8, var_7);
        var_82 = wp::sub(var_8, var_7);
        var_83 = wp::sub(var_9, var_10);
        var_84 = wp::add(var_82, var_83);
        var_85 = wp::div(var_81, var_84);
        // return wp.vec3(0.0, 1.0 - t, t)                                                    <L 1665>
        var_88 = wp::sub(var_87, var_85);
        var_89 = wp::vec_t<3, wp::float32>(var_86, var_88, var_85);
        return var_89;
    }
    var_90 = wp::where(var_72, var_85, var_71);
    // inv = 1.0 / (va + vb + vc)                                                             <L 1668>
    var_92 = wp::add(var_38, var_41);
    var_93 = wp::add(var_92, var_44);
    var_94 = wp::div(var_91, var_93);
    // t = vb * inv                                                                           <L 1669>
    var_95 = wp::mul(var_41, var_94);
    // u = vc * inv                                                                           <L 1670>
    var_96 = wp::mul(var_44, var_94);
    // return wp.vec3(1.0 - t - u, t, u)                                                      <L 1671>
    var_98 = wp::sub(var_97, var_95);
    var_99 = wp::sub(var_98, var_96);
    var_100 = wp::vec_t<3, wp::float32>(var_99, var_95, var_96);
    return var_100;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:2167
static wp::vec_t<4, wp::float32> _tet_weights_0(
    wp::vec_t<3, wp::float32> var_p,
    wp::vec_t<3, wp::float32> var_x0,
    wp::vec_t<3, wp::float32> var_x1,
    wp::vec_t<3, wp::float32> var_x2,
    wp::vec_t<3, wp::float32> var_x3)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::vec_t<3, wp::float32> var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::float32 var_7 = 1e-15;
    bool var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::vec_t<3, wp::float32> var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::float32 var_17 = 1.0;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    bool var_21;
    const wp::float32 var_22 = 0.0;
    bool var_23;
    const wp::float32 var_24 = 0.0;
    bool var_25;
    const wp::float32 var_26 = 0.0;
    bool var_27;
    const wp::float32 var_28 = 0.0;
    bool var_29;
    wp::vec_t<4, wp::float32> var_30;
    const wp::float32 var_31 = 0.25;
    wp::vec_t<4, wp::float32> var_32;
    const wp::float32 var_33 = 10000000000.0;
    wp::float32 var_34;
    wp::vec_t<3, wp::float32> var_35;
    const wp::int32 var_36 = 0;
    wp::float32 var_37;
    wp::vec_t<3, wp::float32> var_38;
    const wp::int32 var_39 = 1;
    wp::float32 var_40;
    wp::vec_t<3, wp::float32> var_41;
    wp::vec_t<3, wp::float32> var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    wp::vec_t<3, wp::float32> var_45;
    wp::vec_t<3, wp::float32> var_46;
    wp::vec_t<3, wp::float32> var_47;
    wp::float32 var_48;
    bool var_49;
    wp::float32 var_50;
    const wp::float32 var_51 = 0.0;
    const wp::int32 var_52 = 0;
    wp::float32 var_53;
    const wp::int32 var_54 = 1;
    wp::float32 var_55;
    const wp::int32 var_56 = 2;
    wp::float32 var_57;
    wp::vec_t<4, wp::float32> var_58;
    wp::vec_t<4, wp::float32> var_59;
    wp::float32 var_60;
    wp::vec_t<3, wp::float32> var_61;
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
    wp::float32 var_74;
    bool var_75;
    wp::float32 var_76;
    const wp::int32 var_77 = 0;
    wp::float32 var_78;
    const wp::float32 var_79 = 0.0;
    const wp::int32 var_80 = 1;
    wp::float32 var_81;
    const wp::int32 var_82 = 2;
    wp::float32 var_83;
    wp::vec_t<4, wp::float32> var_84;
    wp::vec_t<4, wp::float32> var_85;
    wp::float32 var_86;
    wp::vec_t<3, wp::float32> var_87;
    const wp::int32 var_88 = 0;
    wp::float32 var_89;
    wp::vec_t<3, wp::float32> var_90;
    const wp::int32 var_91 = 1;
    wp::float32 var_92;
    wp::vec_t<3, wp::float32> var_93;
    wp::vec_t<3, wp::float32> var_94;
    const wp::int32 var_95 = 2;
    wp::float32 var_96;
    wp::vec_t<3, wp::float32> var_97;
    wp::vec_t<3, wp::float32> var_98;
    wp::vec_t<3, wp::float32> var_99;
    wp::float32 var_100;
    bool var_101;
    wp::float32 var_102;
    const wp::int32 var_103 = 0;
    wp::float32 var_104;
    const wp::int32 var_105 = 1;
    wp::float32 var_106;
    const wp::float32 var_107 = 0.0;
    const wp::int32 var_108 = 2;
    wp::float32 var_109;
    wp::vec_t<4, wp::float32> var_110;
    wp::vec_t<4, wp::float32> var_111;
    wp::float32 var_112;
    wp::vec_t<3, wp::float32> var_113;
    const wp::int32 var_114 = 0;
    wp::float32 var_115;
    wp::vec_t<3, wp::float32> var_116;
    const wp::int32 var_117 = 1;
    wp::float32 var_118;
    wp::vec_t<3, wp::float32> var_119;
    wp::vec_t<3, wp::float32> var_120;
    const wp::int32 var_121 = 2;
    wp::float32 var_122;
    wp::vec_t<3, wp::float32> var_123;
    wp::vec_t<3, wp::float32> var_124;
    wp::vec_t<3, wp::float32> var_125;
    wp::float32 var_126;
    bool var_127;
    const wp::int32 var_128 = 0;
    wp::float32 var_129;
    const wp::int32 var_130 = 1;
    wp::float32 var_131;
    const wp::int32 var_132 = 2;
    wp::float32 var_133;
    const wp::float32 var_134 = 0.0;
    wp::vec_t<4, wp::float32> var_135;
    wp::vec_t<4, wp::float32> var_136;
    //---------
    // forward
    // def _tet_weights(p: wp.vec3, x0: wp.vec3, x1: wp.vec3, x2: wp.vec3, x3: wp.vec3) -> wp.vec4:       <L 2168>
    // e1 = x1 - x0                                                                           <L 2171>
    var_0 = wp::sub(var_x1, var_x0);
    // e2 = x2 - x0                                                                           <L 2172>
    var_1 = wp::sub(var_x2, var_x0);
    // e3 = x3 - x0                                                                           <L 2173>
    var_2 = wp::sub(var_x3, var_x0);
    // ep = p - x0                                                                            <L 2174>
    var_3 = wp::sub(var_p, var_x0);
    // c = wp.cross(e2, e3)                                                                   <L 2175>
    var_4 = wp::cross(var_1, var_2);
    // det = wp.dot(e1, c)                                                                    <L 2176>
    var_5 = wp::dot(var_0, var_4);
    // if wp.abs(det) > MJ_MINVAL:                                                            <L 2177>
    var_6 = wp::abs(var_5);
    var_8 = (var_6 > var_7);
    if (var_8) {
        // w1 = wp.dot(ep, c) / det                                                           <L 2178>
        var_9 = wp::dot(var_3, var_4);
        var_10 = wp::div(var_9, var_5);
        // w2 = wp.dot(e1, wp.cross(ep, e3)) / det                                            <L 2179>
        var_11 = wp::cross(var_3, var_2);
        var_12 = wp::dot(var_0, var_11);
        var_13 = wp::div(var_12, var_5);
        // w3 = wp.dot(e1, wp.cross(e2, ep)) / det                                            <L 2180>
        var_14 = wp::cross(var_1, var_3);
        var_15 = wp::dot(var_0, var_14);
        var_16 = wp::div(var_15, var_5);
        // w0 = 1.0 - w1 - w2 - w3                                                            <L 2181>
        var_18 = wp::sub(var_17, var_10);
        var_19 = wp::sub(var_18, var_13);
        var_20 = wp::sub(var_19, var_16);
        // if w0 >= 0.0 and w1 >= 0.0 and w2 >= 0.0 and w3 >= 0.0:                            <L 2182>
        var_23 = (var_20 >= var_22);
        var_21 = var_23;
        if (var_21) {
            var_25 = (var_10 >= var_24);
            var_21 = var_21 && var_25;
        }
        if (var_21) {
            var_27 = (var_13 >= var_26);
            var_21 = var_21 && var_27;
        }
        if (var_21) {
            var_29 = (var_16 >= var_28);
            var_21 = var_21 && var_29;
        }
        if (var_21) {
            // return wp.vec4(w0, w1, w2, w3)                                                 <L 2183>
            var_30 = wp::vec_t<4, wp::float32>(var_20, var_10, var_13, var_16);
            return var_30;
        }
    }
    // w = wp.vec4(0.25)                                                                      <L 2186>
    var_32 = wp::vec_t<4, wp::float32>(var_31);
    // mindist = float(MJ_MAXVAL)                                                             <L 2187>
    var_34 = wp::float(var_33);
    // wf = tri_weights(p, x1, x2, x3)                                                        <L 2189>
    var_35 = tri_weights_0(var_p, var_x1, var_x2, var_x3);
    // dist = wp.length(wf[0] * x1 + wf[1] * x2 + wf[2] * x3 - p)                             <L 2190>
    var_37 = wp::extract(var_35, var_36);
    var_38 = wp::mul(var_37, var_x1);
    var_40 = wp::extract(var_35, var_39);
    var_41 = wp::mul(var_40, var_x2);
    var_42 = wp::add(var_38, var_41);
    var_44 = wp::extract(var_35, var_43);
    var_45 = wp::mul(var_44, var_x3);
    var_46 = wp::add(var_42, var_45);
    var_47 = wp::sub(var_46, var_p);
    var_48 = wp::length(var_47);
    // if dist < mindist:                                                                     <L 2191>
    var_49 = (var_48 < var_34);
    if (var_49) {
        // mindist = dist                                                                     <L 2192>
        var_50 = wp::copy(var_48);
        // w = wp.vec4(0.0, wf[0], wf[1], wf[2])                                              <L 2193>
        var_53 = wp::extract(var_35, var_52);
        var_55 = wp::extract(var_35, var_54);
        var_57 = wp::extract(var_35, var_56);
        var_58 = wp::vec_t<4, wp::float32>(var_51, var_53, var_55, var_57);
    }
    var_59 = wp::where(var_49, var_58, var_32);
    var_60 = wp::where(var_49, var_50, var_34);
    // wf = tri_weights(p, x0, x2, x3)                                                        <L 2195>
    var_61 = tri_weights_0(var_p, var_x0, var_x2, var_x3);
    // dist = wp.length(wf[0] * x0 + wf[1] * x2 + wf[2] * x3 - p)                             <L 2196>
    var_63 = wp::extract(var_61, var_62);
    var_64 = wp::mul(var_63, var_x0);
    var_66 = wp::extract(var_61, var_65);
    var_67 = wp::mul(var_66, var_x2);
    var_68 = wp::add(var_64, var_67);
    var_70 = wp::extract(var_61, var_69);
    var_71 = wp::mul(var_70, var_x3);
    var_72 = wp::add(var_68, var_71);
    var_73 = wp::sub(var_72, var_p);
    var_74 = wp::length(var_73);
    // if dist < mindist:                                                                     <L 2197>
    var_75 = (var_74 < var_60);
    if (var_75) {
        // mindist = dist                                                                     <L 2198>
        var_76 = wp::copy(var_74);
        // w = wp.vec4(wf[0], 0.0, wf[1], wf[2])                                              <L 2199>
        var_78 = wp::extract(var_61, var_77);
        var_81 = wp::extract(var_61, var_80);
        var_83 = wp::extract(var_61, var_82);
        var_84 = wp::vec_t<4, wp::float32>(var_78, var_79, var_81, var_83);
    }
    var_85 = wp::where(var_75, var_84, var_59);
    var_86 = wp::where(var_75, var_76, var_60);
    // wf = tri_weights(p, x0, x1, x3)                                                        <L 2201>
    var_87 = tri_weights_0(var_p, var_x0, var_x1, var_x3);
    // dist = wp.length(wf[0] * x0 + wf[1] * x1 + wf[2] * x3 - p)                             <L 2202>
    var_89 = wp::extract(var_87, var_88);
    var_90 = wp::mul(var_89, var_x0);
    var_92 = wp::extract(var_87, var_91);
    var_93 = wp::mul(var_92, var_x1);
    var_94 = wp::add(var_90, var_93);
    var_96 = wp::extract(var_87, var_95);
    var_97 = wp::mul(var_96, var_x3);
    var_98 = wp::add(var_94, var_97);
    var_99 = wp::sub(var_98, var_p);
    var_100 = wp::length(var_99);
    // if dist < mindist:                                                                     <L 2203>
    var_101 = (var_100 < var_86);
    if (var_101) {
        // mindist = dist                                                                     <L 2204>
        var_102 = wp::copy(var_100);
        // w = wp.vec4(wf[0], wf[1], 0.0, wf[2])                                              <L 2205>
        var_104 = wp::extract(var_87, var_103);
        var_106 = wp::extract(var_87, var_105);
        var_109 = wp::extract(var_87, var_108);
        var_110 = wp::vec_t<4, wp::float32>(var_104, var_106, var_107, var_109);
    }
    var_111 = wp::where(var_101, var_110, var_85);
    var_112 = wp::where(var_101, var_102, var_86);
    // wf = tri_weights(p, x0, x1, x2)                                                        <L 2207>
    var_113 = tri_weights_0(var_p, var_x0, var_x1, var_x2);
    // dist = wp.length(wf[0] * x0 + wf[1] * x1 + wf[2] * x2 - p)                             <L 2208>
    var_115 = wp::extract(var_113, var_114);
    var_116 = wp::mul(var_115, var_x0);
    var_118 = wp::extract(var_113, var_117);
    var_119 = wp::mul(var_118, var_x1);
    var_120 = wp::add(var_116, var_119);
    var_122 = wp::extract(var_113, var_121);
    var_123 = wp::mul(var_122, var_x2);
    var_124 = wp::add(var_120, var_123);
    var_125 = wp::sub(var_124, var_p);
    var_126 = wp::length(var_125);
    // if dist < mindist:                                                                     <L 2209>
    var_127 = (var_126 < var_112);
    if (var_127) {
        // w = wp.vec4(wf[0], wf[1], wf[2], 0.0)                                              <L 2210>
        var_129 = wp::extract(var_113, var_128);
        var_131 = wp::extract(var_113, var_130);
        var_133 = wp::extract(var_113, var_132);
        var_135 = wp::vec_t<4, wp::float32>(var_129, var_131, var_133, var_134);
    }
    var_136 = wp::where(var_127, var_135, var_111);
    // return w                                                                               <L 2212>
    return var_136;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:2215
static wp::vec_t<4, wp::float32> flex_elem_weights_0(
    wp::array_t<wp::int32> var_flex_dim,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in,
    wp::int32 var_flexid,
    wp::int32 var_elemid,
    wp::vec_t<3, wp::float32> var_pos,
    wp::int32 var_worldid)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    const wp::int32 var_2 = 1;
    wp::int32 var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::int32* var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    wp::int32 var_11;
    wp::int32 var_12;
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
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    wp::int32* var_25;
    wp::int32 var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    wp::vec_t<3, wp::float32>* var_29;
    wp::vec_t<3, wp::float32> var_30;
    const wp::int32 var_31 = 2;
    wp::vec_t<3, wp::float32> var_32;
    const wp::float32 var_33 = 0.0;
    wp::vec_t<4, wp::float32> var_34;
    const wp::int32 var_35 = 1;
    bool var_36;
    wp::vec_t<3, wp::float32> var_37;
    wp::float32 var_38;
    const wp::float32 var_39 = 0.0;
    wp::float32 var_40;
    const wp::float32 var_41 = 1e-15;
    bool var_42;
    wp::vec_t<3, wp::float32> var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    const wp::float32 var_46 = 0.0;
    const wp::float32 var_47 = 1.0;
    wp::float32 var_48;
    wp::float32 var_49;
    const wp::float32 var_50 = 1.0;
    wp::float32 var_51;
    const wp::float32 var_52 = 0.0;
    const wp::float32 var_53 = 0.0;
    wp::vec_t<4, wp::float32> var_54;
    const wp::int32 var_55 = 2;
    bool var_56;
    const wp::int32 var_57 = 2;
    wp::int32 var_58;
    wp::int32* var_59;
    wp::int32 var_60;
    const wp::int32 var_61 = 1;
    wp::int32 var_62;
    wp::vec_t<3, wp::float32>* var_63;
    wp::vec_t<3, wp::float32> var_64;
    const wp::int32 var_65 = 2;
    wp::vec_t<3, wp::float32> var_66;
    wp::vec_t<3, wp::float32> var_67;
    const wp::int32 var_68 = 0;
    wp::float32 var_69;
    const wp::int32 var_70 = 1;
    wp::float32 var_71;
    const wp::int32 var_72 = 2;
    wp::float32 var_73;
    const wp::float32 var_74 = 0.0;
    wp::vec_t<4, wp::float32> var_75;
    const wp::int32 var_76 = 2;
    wp::int32 var_77;
    wp::int32* var_78;
    wp::int32 var_79;
    const wp::int32 var_80 = 1;
    wp::int32 var_81;
    wp::vec_t<3, wp::float32>* var_82;
    wp::vec_t<3, wp::float32> var_83;
    const wp::int32 var_84 = 2;
    wp::vec_t<3, wp::float32> var_85;
    const wp::int32 var_86 = 3;
    wp::int32 var_87;
    wp::int32* var_88;
    wp::int32 var_89;
    const wp::int32 var_90 = 1;
    wp::int32 var_91;
    wp::vec_t<3, wp::float32>* var_92;
    wp::vec_t<3, wp::float32> var_93;
    const wp::int32 var_94 = 2;
    wp::vec_t<3, wp::float32> var_95;
    wp::vec_t<4, wp::float32> var_96;
    wp::vec_t<4, wp::float32> var_97;
    wp::vec_t<3, wp::float32> var_98;
    wp::vec_t<4, wp::float32> var_99;
    const wp::int32 var_100 = 0;
    bool var_101;
    bool var_102;
    bool var_103;
    wp::float32 var_104;
    bool var_105;
    bool var_106;
    wp::float32 var_107;
    wp::float32 var_108;
    const wp::float32 var_109 = 10000000000.0;
    bool var_110;
    const wp::float32 var_111 = 1.0;
    const wp::int32 var_112 = 1;
    wp::int32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    const wp::int32 var_116 = 2;
    bool var_117;
    const wp::float32 var_118 = 0.0;
    wp::float32 var_119;
    const wp::int32 var_120 = 3;
    bool var_121;
    const wp::float32 var_122 = 0.0;
    wp::float32 var_123;
    wp::vec_t<4, wp::float32> var_124;
    wp::vec_t<4, wp::float32> var_125;
    const wp::int32 var_126 = 1;
    bool var_127;
    bool var_128;
    bool var_129;
    wp::float32 var_130;
    bool var_131;
    bool var_132;
    wp::float32 var_133;
    wp::float32 var_134;
    bool var_135;
    const wp::float32 var_136 = 1.0;
    const wp::int32 var_137 = 1;
    wp::int32 var_138;
    wp::float32 var_139;
    wp::float32 var_140;
    const wp::int32 var_141 = 2;
    bool var_142;
    const wp::float32 var_143 = 0.0;
    wp::float32 var_144;
    const wp::int32 var_145 = 3;
    bool var_146;
    const wp::float32 var_147 = 0.0;
    wp::float32 var_148;
    wp::vec_t<4, wp::float32> var_149;
    wp::vec_t<4, wp::float32> var_150;
    wp::float32 var_151;
    const wp::int32 var_152 = 2;
    bool var_153;
    bool var_154;
    bool var_155;
    wp::float32 var_156;
    bool var_157;
    bool var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    bool var_161;
    const wp::float32 var_162 = 1.0;
    const wp::int32 var_163 = 1;
    wp::int32 var_164;
    wp::float32 var_165;
    wp::float32 var_166;
    const wp::int32 var_167 = 2;
    bool var_168;
    const wp::float32 var_169 = 0.0;
    wp::float32 var_170;
    const wp::int32 var_171 = 3;
    bool var_172;
    const wp::float32 var_173 = 0.0;
    wp::float32 var_174;
    wp::vec_t<4, wp::float32> var_175;
    wp::vec_t<4, wp::float32> var_176;
    wp::float32 var_177;
    const wp::int32 var_178 = 3;
    bool var_179;
    bool var_180;
    bool var_181;
    wp::float32 var_182;
    bool var_183;
    bool var_184;
    wp::float32 var_185;
    wp::float32 var_186;
    bool var_187;
    const wp::float32 var_188 = 1.0;
    const wp::int32 var_189 = 1;
    wp::int32 var_190;
    wp::float32 var_191;
    wp::float32 var_192;
    const wp::int32 var_193 = 2;
    bool var_194;
    const wp::float32 var_195 = 0.0;
    wp::float32 var_196;
    const wp::int32 var_197 = 3;
    bool var_198;
    const wp::float32 var_199 = 0.0;
    wp::float32 var_200;
    wp::vec_t<4, wp::float32> var_201;
    wp::vec_t<4, wp::float32> var_202;
    wp::float32 var_203;
    //---------
    // forward
    // def flex_elem_weights(                                                                 <L 2216>
    // dim = flex_dim[flexid]                                                                 <L 2246>
    var_0 = wp::address(var_flex_dim, var_flexid);
    var_3 = wp::load(var_0, var_flex_dim, var_2);
    var_1 = wp::copy(var_3);
    // vertadr = flex_vertadr[flexid]                                                         <L 2247>
    var_4 = wp::address(var_flex_vertadr, var_flexid);
    var_7 = wp::load(var_4, var_flex_vertadr, var_6);
    var_5 = wp::copy(var_7);
    // edata = flex_elemdataadr[flexid] + elemid * (dim + 1)                                  <L 2248>
    var_8 = wp::address(var_flex_elemdataadr, var_flexid);
    var_10 = wp::add(var_1, var_9);
    var_11 = wp::mul(var_elemid, var_10);
    var_14 = wp::load(var_8, var_flex_elemdataadr, var_13);
    var_12 = wp::add(var_14, var_11);
    // x0 = flexvert_xpos_in[worldid, vertadr + flex_elem[edata]]                             <L 2250>
    var_15 = wp::address(var_flex_elem, var_12);
    var_18 = wp::load(var_15, var_flex_elem, var_17);
    var_16 = wp::add(var_5, var_18);
    var_19 = wp::address(var_flexvert_xpos_in, var_worldid, var_16);
    var_22 = wp::load(var_19, var_flexvert_xpos_in, var_21);
    var_20 = wp::copy(var_22);
    // x1 = flexvert_xpos_in[worldid, vertadr + flex_elem[edata + 1]]                         <L 2251>
    var_24 = wp::add(var_12, var_23);
    var_25 = wp::address(var_flex_elem, var_24);
    var_28 = wp::load(var_25, var_flex_elem, var_27);
    var_26 = wp::add(var_5, var_28);
    var_29 = wp::address(var_flexvert_xpos_in, var_worldid, var_26);
    var_32 = wp::load(var_29, var_flexvert_xpos_in, var_31);
    var_30 = wp::copy(var_32);
    // w = wp.vec4(0.0)                                                                       <L 2253>
    var_34 = wp::vec_t<4, wp::float32>(var_33);
    // if dim == 1:                                                                           <L 2254>
    var_36 = (var_1 == var_35);
    if (var_36) {
        // ab = x1 - x0                                                                       <L 2255>
        var_37 = wp::sub(var_30, var_20);
        // len2 = wp.dot(ab, ab)                                                              <L 2256>
        var_38 = wp::dot(var_37, var_37);
        // t = float(0.0)                                                                     <L 2257>
        var_40 = wp::float(var_39);
        // if len2 > MJ_MINVAL:                                                               <L 2258>
        var_42 = (var_38 > var_41);
        if (var_42) {
            // t = wp.clamp(wp.dot(pos - x0, ab) / len2, 0.0, 1.0)                            <L 2259>
            var_43 = wp::sub(var_pos, var_20);
            var_44 = wp::dot(var_43, var_37);
            var_45 = wp::div(var_44, var_38);
            var_48 = wp::clamp(var_45, var_46, var_47);
        }
        var_49 = wp::where(var_42, var_48, var_40);
        // w = wp.vec4(1.0 - t, t, 0.0, 0.0)                                                  <L 2260>
        var_51 = wp::sub(var_50, var_49);
        var_54 = wp::vec_t<4, wp::float32>(var_51, var_49, var_52, var_53);
    }
    else {
        // elif dim == 2:                                                                     <L 2261>
        var_56 = (var_1 == var_55);
        if (var_56) {
            // x2 = flexvert_xpos_in[worldid, vertadr + flex_elem[edata + 2]]                 <L 2262>
            var_58 = wp::add(var_12, var_57);
            var_59 = wp::address(var_flex_elem, var_58);
            var_62 = wp::load(var_59, var_flex_elem, var_61);
            var_60 = wp::add(var_5, var_62);
            var_63 = wp::address(var_flexvert_xpos_in, var_worldid, var_60);
            var_66 = wp::load(var_63, var_flexvert_xpos_in, var_65);
            var_64 = wp::copy(var_66);
            // wt = tri_weights(pos, x0, x1, x2)                                              <L 2263>
            var_67 = tri_weights_0(var_pos, var_20, var_30, var_64);
            // w = wp.vec4(wt[0], wt[1], wt[2], 0.0)                                          <L 2264>
            var_69 = wp::extract(var_67, var_68);
            var_71 = wp::extract(var_67, var_70);
            var_73 = wp::extract(var_67, var_72);
            var_75 = wp::vec_t<4, wp::float32>(var_69, var_71, var_73, var_74);
        }
        else {
            // x2 = flexvert_xpos_in[worldid, vertadr + flex_elem[edata + 2]]                 <L 2266>
            var_77 = wp::add(var_12, var_76);
            var_78 = wp::address(var_flex_elem, var_77);
            var_81 = wp::load(var_78, var_flex_elem, var_80);
            var_79 = wp::add(var_5, var_81);
            var_82 = wp::address(var_flexvert_xpos_in, var_worldid, var_79);
            var_85 = wp::load(var_82, var_flexvert_xpos_in, var_84);
            var_83 = wp::copy(var_85);
            // x3 = flexvert_xpos_in[worldid, vertadr + flex_elem[edata + 3]]                 <L 2267>
            var_87 = wp::add(var_12, var_86);
            var_88 = wp::address(var_flex_elem, var_87);
            var_91 = wp::load(var_88, var_flex_elem, var_90);
            var_89 = wp::add(var_5, var_91);
            var_92 = wp::address(var_flexvert_xpos_in, var_worldid, var_89);
            var_95 = wp::load(var_92, var_flexvert_xpos_in, var_94);
            var_93 = wp::copy(var_95);
            // w = _tet_weights(pos, x0, x1, x2, x3)                                          <L 2268>
            var_96 = _tet_weights_0(var_pos, var_20, var_30, var_83, var_93);
        }
        var_97 = wp::where(var_56, var_75, var_96);
        var_98 = wp::where(var_56, var_64, var_83);
    }
    var_99 = wp::where(var_36, var_54, var_97);
    // for i in range(4):                                                                     <L 2271>
    // if i <= dim and (not wp.isfinite(w[i]) or wp.abs(w[i]) > MJ_MAXVAL):                   <L 2272>
    var_102 = (var_100 <= var_1);
    var_101 = var_102;
    if (var_101) {
        var_104 = wp::extract(var_99, var_100);
        var_105 = wp::isfinite(var_104);
        var_106 = wp::unot(var_105);
        var_103 = var_106;
        if (!var_103) {
            var_107 = wp::extract(var_99, var_100);
            var_108 = wp::abs(var_107);
            var_110 = (var_108 > var_109);
            var_103 = var_103 || var_110;
        }
        var_101 = var_101 && var_103;
    }
    if (var_101) {
        // inv = 1.0 / float(dim + 1)                                                         <L 2273>
        var_113 = wp::add(var_1, var_112);
        var_114 = wp::float(var_113);
        var_115 = wp::div(var_111, var_114);
        // w = wp.vec4(inv, inv, wp.where(dim >= 2, inv, 0.0), wp.where(dim == 3, inv, 0.0))       <L 2274>
        var_117 = (var_1 >= var_116);
        var_119 = wp::where(var_117, var_115, var_118);
        var_121 = (var_1 == var_120);
        var_123 = wp::where(var_121, var_115, var_122);
        var_124 = wp::vec_t<4, wp::float32>(var_115, var_115, var_119, var_123);
    }
    var_125 = wp::where(var_101, var_124, var_99);
    // if i <= dim and (not wp.isfinite(w[i]) or wp.abs(w[i]) > MJ_MAXVAL):                   <L 2272>
    var_128 = (var_126 <= var_1);
    var_127 = var_128;
    if (var_127) {
        var_130 = wp::extract(var_125, var_126);
        var_131 = wp::isfinite(var_130);
        var_132 = wp::unot(var_131);
        var_129 = var_132;
        if (!var_129) {
            var_133 = wp::extract(var_125, var_126);
            var_134 = wp::abs(var_133);
            var_135 = (var_134 > var_109);
            var_129 = var_129 || var_135;
        }
        var_127 = var_127 && var_129;
    }
    if (var_127) {
        // inv = 1.0 / float(dim + 1)                                                         <L 2273>
        var_138 = wp::add(var_1, var_137);
        var_139 = wp::float(var_138);
        var_140 = wp::div(var_136, var_139);
        // w = wp.vec4(inv, inv, wp.where(dim >= 2, inv, 0.0), wp.where(dim == 3, inv, 0.0))       <L 2274>
        var_142 = (var_1 >= var_141);
        var_144 = wp::where(var_142, var_140, var_143);
        var_146 = (var_1 == var_145);
        var_148 = wp::where(var_146, var_140, var_147);
        var_149 = wp::vec_t<4, wp::float32>(var_140, var_140, var_144, var_148);
    }
    var_150 = wp::where(var_127, var_149, var_125);
    var_151 = wp::where(var_127, var_140, var_115);
    // if i <= dim and (not wp.isfinite(w[i]) or wp.abs(w[i]) > MJ_MAXVAL):                   <L 2272>
    var_154 = (var_152 <= var_1);
    var_153 = var_154;
    if (var_153) {
        var_156 = wp::extract(var_150, var_152);
        var_157 = wp::isfinite(var_156);
        var_158 = wp::unot(var_157);
        var_155 = var_158;
        if (!var_155) {
            var_159 = wp::extract(var_150, var_152);
            var_160 = wp::abs(var_159);
            var_161 = (var_160 > var_109);
            var_155 = var_155 || var_161;
        }
        var_153 = var_153 && var_155;
    }
    if (var_153) {
        // inv = 1.0 / float(dim + 1)                                                         <L 2273>
        var_164 = wp::add(var_1, var_163);
        var_165 = wp::float(var_164);
        var_166 = wp::div(var_162, var_165);
        // w = wp.vec4(inv, inv, wp.where(dim >= 2, inv, 0.0), wp.where(dim == 3, inv, 0.0))       <L 2274>
        var_168 = (var_1 >= var_167);
        var_170 = wp::where(var_168, var_166, var_169);
        var_172 = (var_1 == var_171);
        var_174 = wp::where(var_172, var_166, var_173);
        var_175 = wp::vec_t<4, wp::float32>(var_166, var_166, var_170, var_174);
    }
    var_176 = wp::where(var_153, var_175, var_150);
    var_177 = wp::where(var_153, var_166, var_151);
    // if i <= dim and (not wp.isfinite(w[i]) or wp.abs(w[i]) > MJ_MAXVAL):                   <L 2272>
    var_180 = (var_178 <= var_1);
    var_179 = var_180;
    if (var_179) {
        var_182 = wp::extract(var_176, var_178);
        var_183 = wp::isfinite(var_182);
        var_184 = wp::unot(var_183);
        var_181 = var_184;
        if (!var_181) {
            var_185 = wp::extract(var_176, var_178);
            var_186 = wp::abs(var_185);
            var_187 = (var_186 > var_109);
            var_181 = var_181 || var_187;
        }
        var_179 = var_179 && var_181;
    }
    if (var_179) {
        // inv = 1.0 / float(dim + 1)                                                         <L 2273>
        var_190 = wp::add(var_1, var_189);
        var_191 = wp::float(var_190);
        var_192 = wp::div(var_188, var_191);
        // w = wp.vec4(inv, inv, wp.where(dim >= 2, inv, 0.0), wp.where(dim == 3, inv, 0.0))       <L 2274>
        var_194 = (var_1 >= var_193);
        var_196 = wp::where(var_194, var_192, var_195);
        var_198 = (var_1 == var_197);
        var_200 = wp::where(var_198, var_192, var_199);
        var_201 = wp::vec_t<4, wp::float32>(var_192, var_192, var_196, var_200);
    }
    var_202 = wp::where(var_179, var_201, var_176);
    var_203 = wp::where(var_179, var_192, var_177);
    // return w                                                                               <L 2276>
    return var_202;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:225
static bool rod_has_twist_0(
    wp::array_t<bool> var_flex_rod_has_twist,
    wp::int32 var_f)
{
    //---------
    // primal vars
    bool* var_0;
    bool var_1;
    const wp::int32 var_2 = 1;
    bool var_3;
    //---------
    // forward
    // def rod_has_twist(                                                                     <L 226>
    // return bool(flex_rod_has_twist[f])                                                     <L 233>
    var_0 = wp::address(var_flex_rod_has_twist, var_f);
    var_3 = wp::load(var_0, var_flex_rod_has_twist, var_2);
    var_1 = bool(var_3);
    return var_1;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:293
static void rod_edge_twist_jnt_0(
    wp::array_t<wp::int32> var_flex_elemadr,
    wp::array_t<wp::int32> var_flex_elemnum,
    wp::array_t<wp::int32> var_flex_rod_edgeadr,
    wp::array_t<wp::int32> var_flex_rod_edgenum,
    wp::array_t<wp::int32> var_flex_rodedge_jnt,
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_elem_rodedge,
    wp::int32 var_f,
    wp::int32 var_elem,
    wp::int32 & ret_0,
    wp::float32 & ret_1)
{
    //---------
    // primal vars
    bool var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    wp::int32* var_3;
    bool var_4;
    const wp::int32 var_5 = 1;
    wp::int32 var_6;
    const wp::int32 var_7 = -1;
    const wp::float32 var_8 = 1.0;
    wp::int32* var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    wp::vec_t<2, wp::int32>* var_13;
    wp::vec_t<2, wp::int32> var_14;
    const wp::int32 var_15 = 1;
    wp::vec_t<2, wp::int32> var_16;
    const wp::int32 var_17 = 0;
    wp::int32 var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::float32 var_21;
    bool var_22;
    const wp::int32 var_23 = 0;
    bool var_24;
    wp::int32* var_25;
    bool var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    const wp::int32 var_29 = -1;
    const wp::float32 var_30 = 1.0;
    wp::int32* var_31;
    wp::int32 var_32;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::int32* var_35;
    wp::int32 var_36;
    const wp::int32 var_37 = 1;
    wp::int32 var_38;
    //---------
    // forward
    // def rod_edge_twist_jnt(                                                                <L 294>
    // if elem < 0 or elem >= flex_elemnum[f]:                                                <L 307>
    var_2 = (var_elem < var_1);
    var_0 = var_2;
    if (!var_0) {
        var_3 = wp::address(var_flex_elemnum, var_f);
        var_6 = wp::load(var_3, var_flex_elemnum, var_5);
        var_4 = (var_elem >= var_6);
        var_0 = var_0 || var_4;
    }
    if (var_0) {
        // return -1, 1.0                                                                     <L 308>
        ret_0 = var_7;
        ret_1 = var_8;
        return;
    }
    // info = flex_elem_rodedge[flex_elemadr[f] + elem]                                       <L 309>
    var_9 = wp::address(var_flex_elemadr, var_f);
    var_12 = wp::load(var_9, var_flex_elemadr, var_11);
    var_10 = wp::add(var_12, var_elem);
    var_13 = wp::address(var_flex_elem_rodedge, var_10);
    var_16 = wp::load(var_13, var_flex_elem_rodedge, var_15);
    var_14 = wp::copy(var_16);
    // c = info[0]                                                                            <L 310>
    var_18 = wp::extract(var_14, var_17);
    // sgn = float(info[1])                                                                   <L 311>
    var_20 = wp::extract(var_14, var_19);
    var_21 = wp::float(var_20);
    // if c < 0 or c >= flex_rod_edgenum[f]:                                                  <L 312>
    var_24 = (var_18 < var_23);
    var_22 = var_24;
    if (!var_22) {
        var_25 = wp::address(var_flex_rod_edgenum, var_f);
        var_28 = wp::load(var_25, var_flex_rod_edgenum, var_27);
        var_26 = (var_18 >= var_28);
        var_22 = var_22 || var_26;
    }
    if (var_22) {
        // return -1, 1.0                                                                     <L 313>
        ret_0 = var_29;
        ret_1 = var_30;
        return;
    }
    // return flex_rodedge_jnt[flex_rod_edgeadr[f] + c], sgn                                  <L 314>
    var_31 = wp::address(var_flex_rod_edgeadr, var_f);
    var_34 = wp::load(var_31, var_flex_rod_edgeadr, var_33);
    var_32 = wp::add(var_34, var_18);
    var_35 = wp::address(var_flex_rodedge_jnt, var_32);
    var_38 = wp::load(var_35, var_flex_rodedge_jnt, var_37);
    var_36 = wp::copy(var_38);
    ret_0 = var_36;
    ret_1 = var_21;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:333
static void rod_edge_state_0(
    wp::array_t<wp::float32> var_plastic_in,
    wp::int32 var_worldid,
    wp::int32 var_padr,
    wp::int32 var_c,
    bool & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const bool var_2 = false;
    const wp::float32 var_3 = 0.0;
    wp::vec_t<3, wp::float32> var_4;
    const wp::float32 var_5 = 0.0;
    wp::vec_t<3, wp::float32> var_6;
    const wp::int32 var_7 = 6;
    wp::int32 var_8;
    wp::int32 var_9;
    const wp::int32 var_10 = 0;
    wp::int32 var_11;
    wp::float32* var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::float32* var_15;
    const wp::int32 var_16 = 2;
    wp::int32 var_17;
    wp::float32* var_18;
    wp::vec_t<3, wp::float32> var_19;
    const wp::int32 var_20 = 2;
    wp::float32 var_21;
    const wp::int32 var_22 = 2;
    wp::float32 var_23;
    const wp::int32 var_24 = 2;
    wp::float32 var_25;
    const wp::int32 var_26 = 3;
    wp::int32 var_27;
    wp::float32* var_28;
    const wp::int32 var_29 = 4;
    wp::int32 var_30;
    wp::float32* var_31;
    const wp::int32 var_32 = 5;
    wp::int32 var_33;
    wp::float32* var_34;
    wp::vec_t<3, wp::float32> var_35;
    const wp::int32 var_36 = 2;
    wp::float32 var_37;
    const wp::int32 var_38 = 2;
    wp::float32 var_39;
    const wp::int32 var_40 = 2;
    wp::float32 var_41;
    bool var_42;
    wp::float32 var_43;
    const wp::float32 var_44 = 0.25;
    bool var_45;
    wp::float32 var_46;
    const wp::float32 var_47 = 0.25;
    bool var_48;
    const bool var_49 = true;
    const bool var_50 = false;
    const wp::float32 var_51 = 0.0;
    wp::vec_t<3, wp::float32> var_52;
    const wp::float32 var_53 = 0.0;
    wp::vec_t<3, wp::float32> var_54;
    //---------
    // forward
    // def rod_edge_state(                                                                    <L 334>
    // if padr < 0:                                                                           <L 343>
    var_1 = (var_padr < var_0);
    if (var_1) {
        // return False, wp.vec3(0.0), wp.vec3(0.0)                                           <L 344>
        var_4 = wp::vec_t<3, wp::float32>(var_3);
        var_6 = wp::vec_t<3, wp::float32>(var_5);
        ret_0 = var_2;
        ret_1 = var_4;
        ret_2 = var_6;
        return;
    }
    // base = padr + 6 * c                                                                    <L 345>
    var_8 = wp::mul(var_7, var_c);
    var_9 = wp::add(var_padr, var_8);
    // t_s = wp.vec3(                                                                         <L 346>
    // plastic_in[worldid, base + 0],                                                         <L 347>
    var_11 = wp::add(var_9, var_10);
    var_12 = wp::address(var_plastic_in, var_worldid, var_11);
    // plastic_in[worldid, base + 1],                                                         <L 348>
    var_14 = wp::add(var_9, var_13);
    var_15 = wp::address(var_plastic_in, var_worldid, var_14);
    // plastic_in[worldid, base + 2],                                                         <L 349>
    var_17 = wp::add(var_9, var_16);
    var_18 = wp::address(var_plastic_in, var_worldid, var_17);
    var_21 = wp::load(var_12, var_plastic_in, var_20);
    var_23 = wp::load(var_15, var_plastic_in, var_22);
    var_25 = wp::load(var_18, var_plastic_in, var_24);
    var_19 = wp::vec_t<3, wp::float32>(var_21, var_23, var_25);
    // u_s = wp.vec3(                                                                         <L 351>
    // plastic_in[worldid, base + 3],                                                         <L 352>
    var_27 = wp::add(var_9, var_26);
    var_28 = wp::address(var_plastic_in, var_worldid, var_27);
    // plastic_in[worldid, base + 4],                                                         <L 353>
    var_30 = wp::add(var_9, var_29);
    var_31 = wp::address(var_plastic_in, var_worldid, var_30);
    // plastic_in[worldid, base + 5],                                                         <L 354>
    var_33 = wp::add(var_9, var_32);
    var_34 = wp::address(var_plastic_in, var_worldid, var_33);
    var_37 = wp::load(var_28, var_plastic_in, var_36);
    var_39 = wp::load(var_31, var_plastic_in, var_38);
    var_41 = wp::load(var_34, var_plastic_in, var_40);
    var_35 = wp::vec_t<3, wp::float32>(var_37, var_39, var_41);
    // if wp.dot(t_s, t_s) > 0.25 and wp.dot(u_s, u_s) > 0.25:                                <L 356>
    var_43 = wp::dot(var_19, var_19);
    var_45 = (var_43 > var_44);
    var_42 = var_45;
    if (var_42) {
        var_46 = wp::dot(var_35, var_35);
        var_48 = (var_46 > var_47);
        var_42 = var_42 && var_48;
    }
    if (var_42) {
        // return True, t_s, u_s                                                              <L 357>
        ret_0 = var_49;
        ret_1 = var_19;
        ret_2 = var_35;
        return;
    }
    // return False, wp.vec3(0.0), wp.vec3(0.0)                                               <L 358>
    var_52 = wp::vec_t<3, wp::float32>(var_51);
    var_54 = wp::vec_t<3, wp::float32>(var_53);
    ret_0 = var_50;
    ret_1 = var_52;
    ret_2 = var_54;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:660
static void rod_contact_side_params_0(
    wp::array_t<wp::int32> var_jnt_dofadr,
    wp::array_t<wp::int32> var_geom_type,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemadr,
    wp::array_t<wp::int32> var_flex_elemnum,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_plasticadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<bool> var_flex_rod_has_twist,
    wp::array_t<wp::int32> var_flex_rod_edgeadr,
    wp::array_t<wp::int32> var_flex_rod_edgenum,
    wp::array_t<wp::int32> var_flex_rodedge_jnt,
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_elem_rodedge,
    wp::array_t<wp::int32> var_flex_vert_rodelem,
    wp::array_t<wp::float32> var_plastic_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in,
    wp::int32 var_worldid,
    wp::int32 var_side,
    wp::vec_t<2, wp::int32> var_geom,
    wp::vec_t<2, wp::int32> var_flex,
    wp::vec_t<2, wp::int32> var_elem,
    wp::vec_t<2, wp::int32> var_vert,
    wp::float32 var_con_dist,
    wp::vec_t<3, wp::float32> var_con_pos,
    wp::vec_t<3, wp::float32> var_con_normal,
    wp::int32 & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    bool & ret_3,
    wp::int32 & ret_4,
    wp::int32 & ret_5,
    wp::vec_t<3, wp::float32> & ret_6,
    wp::vec_t<3, wp::float32> & ret_7,
    wp::float32 & ret_8,
    wp::float32 & ret_9,
    wp::float32 & ret_10,
    wp::vec_t<3, wp::float32> & ret_11,
    wp::vec_t<3, wp::float32> & ret_12,
    wp::vec_t<3, wp::float32> & ret_13,
    wp::vec_t<3, wp::float32> & ret_14)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::vec_t<3, wp::float32> var_1;
    wp::int32 var_2;
    bool var_3;
    const wp::int32 var_4 = 0;
    bool var_5;
    wp::int32* var_6;
    const wp::int32 var_7 = 0;
    bool var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    bool var_11;
    bool var_12;
    const wp::int32 var_13 = -1;
    const bool var_14 = false;
    const wp::int32 var_15 = -1;
    const wp::int32 var_16 = -1;
    const wp::float32 var_17 = 0.0;
    const wp::float32 var_18 = 0.0;
    const wp::float32 var_19 = 0.0;
    wp::int32* var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::int32 var_24;
    const wp::int32 var_25 = 0;
    bool var_26;
    wp::int32 var_27;
    wp::int32 var_28;
    const wp::int32 var_29 = 0;
    bool var_30;
    wp::int32 var_31;
    wp::int32 var_32;
    wp::int32* var_33;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    const wp::int32 var_37 = -1;
    wp::int32 var_38;
    wp::int32 var_39;
    bool var_40;
    const wp::int32 var_41 = 0;
    bool var_42;
    wp::int32* var_43;
    bool var_44;
    const wp::int32 var_45 = 1;
    wp::int32 var_46;
    const wp::int32 var_47 = -1;
    const bool var_48 = false;
    const wp::int32 var_49 = -1;
    const wp::int32 var_50 = -1;
    const wp::float32 var_51 = 0.0;
    const wp::float32 var_52 = 0.0;
    const wp::float32 var_53 = 0.0;
    wp::int32* var_54;
    const wp::int32 var_55 = 2;
    wp::int32 var_56;
    wp::int32 var_57;
    const wp::int32 var_58 = 1;
    wp::int32 var_59;
    const wp::int32 var_60 = 0;
    wp::int32 var_61;
    wp::int32* var_62;
    wp::int32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    const wp::int32 var_66 = 1;
    wp::int32 var_67;
    wp::int32* var_68;
    wp::int32 var_69;
    const wp::int32 var_70 = 1;
    wp::int32 var_71;
    bool var_72;
    const wp::int32 var_73 = 1;
    wp::int32 var_74;
    wp::int32 var_75;
    bool var_76;
    bool var_77;
    const wp::int32 var_78 = 1;
    wp::int32 var_79;
    wp::int32 var_80;
    bool var_81;
    const wp::int32 var_82 = 1;
    wp::int32 var_83;
    wp::int32 var_84;
    bool var_85;
    const wp::int32 var_86 = -1;
    const bool var_87 = false;
    const wp::int32 var_88 = -1;
    const wp::int32 var_89 = -1;
    const wp::float32 var_90 = 0.0;
    const wp::float32 var_91 = 0.0;
    const wp::float32 var_92 = 0.0;
    wp::int32 var_93;
    wp::vec_t<3, wp::float32>* var_94;
    wp::vec_t<3, wp::float32> var_95;
    const wp::int32 var_96 = 2;
    wp::vec_t<3, wp::float32> var_97;
    wp::int32 var_98;
    wp::vec_t<3, wp::float32>* var_99;
    wp::vec_t<3, wp::float32> var_100;
    const wp::int32 var_101 = 2;
    wp::vec_t<3, wp::float32> var_102;
    wp::vec_t<3, wp::float32> var_103;
    wp::float32 var_104;
    const wp::float32 var_105 = 1e-15;
    bool var_106;
    const wp::int32 var_107 = -1;
    const bool var_108 = false;
    const wp::int32 var_109 = -1;
    const wp::int32 var_110 = -1;
    const wp::float32 var_111 = 0.0;
    const wp::float32 var_112 = 0.0;
    const wp::float32 var_113 = 0.0;
    const wp::float32 var_114 = 1.0;
    wp::float32 var_115;
    wp::vec_t<3, wp::float32> var_116;
    const wp::int32 var_117 = 1;
    bool var_118;
    const wp::float32 var_119 = 1.0;
    const wp::float32 var_120 = -1.0;
    wp::float32 var_121;
    const wp::float32 var_122 = 0.0;
    const wp::float32 var_123 = 0.0;
    wp::vec_t<3, wp::float32> var_124;
    wp::int32 var_125;
    const wp::int32 var_126 = 0;
    bool var_127;
    wp::int32 var_128;
    bool var_129;
    const wp::float32 var_130 = 1.0;
    const wp::float32 var_131 = 0.0;
    wp::float32 var_132;
    const wp::float32 var_133 = 1.0;
    wp::float32 var_134;
    const wp::float32 var_135 = 0.0;
    bool var_136;
    wp::vec_t<3, wp::float32> var_137;
    wp::vec_t<3, wp::float32> var_138;
    const wp::int32 var_139 = 1;
    wp::int32 var_140;
    wp::int32 var_141;
    bool var_142;
    const wp::int32 var_143 = 0;
    bool var_144;
    wp::int32* var_145;
    const wp::int32 var_146 = 0;
    const wp::int32 var_147 = 0;
    wp::int32 var_148;
    bool var_149;
    const wp::int32 var_150 = 1;
    wp::int32 var_151;
    const wp::float32 var_152 = 0.5;
    wp::float32 var_153;
    wp::float32 var_154;
    wp::vec_t<3, wp::float32> var_155;
    wp::vec_t<3, wp::float32> var_156;
    wp::vec_t<3, wp::float32> var_157;
    wp::vec_t<3, wp::float32> var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    const wp::float32 var_161 = 0.0;
    const wp::float32 var_162 = 1.0;
    wp::float32 var_163;
    const wp::float32 var_164 = 1.0;
    wp::float32 var_165;
    wp::vec_t<3, wp::float32> var_166;
    wp::vec_t<3, wp::float32> var_167;
    wp::vec_t<3, wp::float32> var_168;
    wp::vec_t<3, wp::float32> var_169;
    wp::float32 var_170;
    wp::float32 var_171;
    wp::vec_t<3, wp::float32> var_172;
    wp::float32 var_173;
    wp::vec_t<3, wp::float32> var_174;
    wp::vec_t<3, wp::float32> var_175;
    wp::vec_t<3, wp::float32> var_176;
    wp::int32 var_177;
    wp::float32 var_178;
    const wp::int32 var_179 = 0;
    bool var_180;
    wp::int32* var_181;
    wp::int32 var_182;
    const wp::int32 var_183 = 1;
    wp::int32 var_184;
    const wp::int32 var_185 = -1;
    wp::int32 var_186;
    wp::float32 var_187;
    wp::vec_t<3, wp::float32> var_188;
    wp::vec_t<3, wp::float32> var_189;
    wp::int32 var_190;
    wp::int32* var_191;
    wp::int32 var_192;
    const wp::int32 var_193 = 1;
    wp::int32 var_194;
    wp::int32 var_195;
    wp::int32* var_196;
    wp::int32 var_197;
    const wp::int32 var_198 = 1;
    wp::int32 var_199;
    bool var_200;
    const bool var_201 = false;
    const wp::int32 var_202 = -1;
    const wp::int32 var_203 = -1;
    const wp::float32 var_204 = 0.0;
    const wp::float32 var_205 = 0.0;
    const wp::float32 var_206 = 0.0;
    wp::int32* var_207;
    wp::int32 var_208;
    const wp::int32 var_209 = 1;
    wp::int32 var_210;
    wp::vec_t<2, wp::int32>* var_211;
    const wp::int32 var_212 = 0;
    wp::int32 var_213;
    const wp::int32 var_214 = 1;
    wp::vec_t<2, wp::int32> var_215;
    wp::vec_t<3, wp::float32> var_216;
    const wp::int32 var_217 = 0;
    bool var_218;
    wp::int32* var_219;
    bool var_220;
    wp::vec_t<3, wp::float32> var_221;
    wp::vec_t<3, wp::float32> var_222;
    const wp::int32 var_223 = 1;
    wp::int32 var_224;
    bool var_225;
    wp::vec_t<3, wp::float32> var_226;
    const wp::float32 var_227 = 1.0;
    wp::float32 var_228;
    wp::float32 var_229;
    wp::float32 var_230;
    bool var_231;
    const wp::float32 var_232 = -1.0;
    wp::float32 var_233;
    wp::vec_t<3, wp::float32> var_234;
    wp::vec_t<3, wp::float32> var_235;
    wp::vec_t<3, wp::float32> var_236;
    wp::vec_t<3, wp::float32> var_237;
    wp::vec_t<3, wp::float32> var_238;
    const bool var_239 = true;
    //---------
    // forward
    // def rod_contact_side_params(                                                           <L 661>
    // z3 = wp.vec3(0.0)                                                                      <L 709>
    var_1 = wp::vec_t<3, wp::float32>(var_0);
    // f = flex[side]                                                                         <L 710>
    var_2 = wp::extract(var_flex, var_side);
    // if f < 0 or flex_elemnum[f] <= 0 or not rod_has_twist(flex_rod_has_twist, f):          <L 711>
    var_5 = (var_2 < var_4);
    var_3 = var_5;
    if (!var_3) {
        var_6 = wp::address(var_flex_elemnum, var_2);
        var_10 = wp::load(var_6, var_flex_elemnum, var_9);
        var_8 = (var_10 <= var_7);
        var_3 = var_3 || var_8;
    }
    if (!var_3) {
        var_11 = rod_has_twist_0(var_flex_rod_has_twist, var_2);
        var_12 = wp::unot(var_11);
        var_3 = var_3 || var_12;
    }
    if (var_3) {
        // return -1, z3, z3, False, -1, -1, z3, z3, 0.0, 0.0, 0.0, z3, z3, z3, z3            <L 712>
        ret_0 = var_13;
        ret_1 = var_1;
        ret_2 = var_1;
        ret_3 = var_14;
        ret_4 = var_15;
        ret_5 = var_16;
        ret_6 = var_1;
        ret_7 = var_1;
        ret_8 = var_17;
        ret_9 = var_18;
        ret_10 = var_19;
        ret_11 = var_1;
        ret_12 = var_1;
        ret_13 = var_1;
        ret_14 = var_1;
        return;
    }
    // va = flex_vertadr[f]                                                                   <L 714>
    var_20 = wp::address(var_flex_vertadr, var_2);
    var_23 = wp::load(var_20, var_flex_vertadr, var_22);
    var_21 = wp::copy(var_23);
    // elem_id = elem[side] if elem[side] >= 0 else (flex_vert_rodelem[va + vert[side]] if vert[side] >= 0 else -1)       <L 715>
    var_24 = wp::extract(var_elem, var_side);
    var_26 = (var_24 >= var_25);
    if (var_26) {
        var_27 = wp::extract(var_elem, var_side);
    }
    else {
        var_28 = wp::extract(var_vert, var_side);
        var_30 = (var_28 >= var_29);
        if (var_30) {
            var_31 = wp::extract(var_vert, var_side);
            var_32 = wp::add(var_21, var_31);
            var_33 = wp::address(var_flex_vert_rodelem, var_32);
            var_36 = wp::load(var_33, var_flex_vert_rodelem, var_35);
            var_34 = wp::copy(var_36);
        }
        else {
        }
        var_38 = wp::where(var_30, var_34, var_37);
    }
    var_39 = wp::where(var_26, var_27, var_38);
    // if elem_id < 0 or elem_id >= flex_elemnum[f]:                                          <L 716>
    var_42 = (var_39 < var_41);
    var_40 = var_42;
    if (!var_40) {
        var_43 = wp::address(var_flex_elemnum, var_2);
        var_46 = wp::load(var_43, var_flex_elemnum, var_45);
        var_44 = (var_39 >= var_46);
        var_40 = var_40 || var_44;
    }
    if (var_40) {
        // return -1, z3, z3, False, -1, -1, z3, z3, 0.0, 0.0, 0.0, z3, z3, z3, z3            <L 717>
        ret_0 = var_47;
        ret_1 = var_1;
        ret_2 = var_1;
        ret_3 = var_48;
        ret_4 = var_49;
        ret_5 = var_50;
        ret_6 = var_1;
        ret_7 = var_1;
        ret_8 = var_51;
        ret_9 = var_52;
        ret_10 = var_53;
        ret_11 = var_1;
        ret_12 = var_1;
        ret_13 = var_1;
        ret_14 = var_1;
        return;
    }
    // ed = flex_elemdataadr[f] + 2 * elem_id                                                 <L 719>
    var_54 = wp::address(var_flex_elemdataadr, var_2);
    var_56 = wp::mul(var_55, var_39);
    var_59 = wp::load(var_54, var_flex_elemdataadr, var_58);
    var_57 = wp::add(var_59, var_56);
    // ev0 = flex_elem[ed + 0]                                                                <L 720>
    var_61 = wp::add(var_57, var_60);
    var_62 = wp::address(var_flex_elem, var_61);
    var_65 = wp::load(var_62, var_flex_elem, var_64);
    var_63 = wp::copy(var_65);
    // ev1 = flex_elem[ed + 1]                                                                <L 721>
    var_67 = wp::add(var_57, var_66);
    var_68 = wp::address(var_flex_elem, var_67);
    var_71 = wp::load(var_68, var_flex_elem, var_70);
    var_69 = wp::copy(var_71);
    // if flex[1 - side] == f and (vert[1 - side] == ev0 or vert[1 - side] == ev1):           <L 722>
    var_74 = wp::sub(var_73, var_side);
    var_75 = wp::extract(var_flex, var_74);
    var_76 = (var_75 == var_2);
    var_72 = var_76;
    if (var_72) {
        var_79 = wp::sub(var_78, var_side);
        var_80 = wp::extract(var_vert, var_79);
        var_81 = (var_80 == var_63);
        var_77 = var_81;
        if (!var_77) {
            var_83 = wp::sub(var_82, var_side);
            var_84 = wp::extract(var_vert, var_83);
            var_85 = (var_84 == var_69);
            var_77 = var_77 || var_85;
        }
        var_72 = var_72 && var_77;
    }
    if (var_72) {
        // return -1, z3, z3, False, -1, -1, z3, z3, 0.0, 0.0, 0.0, z3, z3, z3, z3            <L 723>
        ret_0 = var_86;
        ret_1 = var_1;
        ret_2 = var_1;
        ret_3 = var_87;
        ret_4 = var_88;
        ret_5 = var_89;
        ret_6 = var_1;
        ret_7 = var_1;
        ret_8 = var_90;
        ret_9 = var_91;
        ret_10 = var_92;
        ret_11 = var_1;
        ret_12 = var_1;
        ret_13 = var_1;
        ret_14 = var_1;
        return;
    }
    // x0 = flexvert_xpos_in[worldid, va + ev0]                                               <L 725>
    var_93 = wp::add(var_21, var_63);
    var_94 = wp::address(var_flexvert_xpos_in, var_worldid, var_93);
    var_97 = wp::load(var_94, var_flexvert_xpos_in, var_96);
    var_95 = wp::copy(var_97);
    // x1 = flexvert_xpos_in[worldid, va + ev1]                                               <L 726>
    var_98 = wp::add(var_21, var_69);
    var_99 = wp::address(var_flexvert_xpos_in, var_worldid, var_98);
    var_102 = wp::load(var_99, var_flexvert_xpos_in, var_101);
    var_100 = wp::copy(var_102);
    // evec = x1 - x0                                                                         <L 727>
    var_103 = wp::sub(var_100, var_95);
    // le = wp.length(evec)                                                                   <L 728>
    var_104 = wp::length(var_103);
    // if le < MJ_MINVAL:                                                                     <L 729>
    var_106 = (var_104 < var_105);
    if (var_106) {
        // return -1, z3, z3, False, -1, -1, z3, z3, 0.0, 0.0, 0.0, z3, z3, z3, z3            <L 730>
        ret_0 = var_107;
        ret_1 = var_1;
        ret_2 = var_1;
        ret_3 = var_108;
        ret_4 = var_109;
        ret_5 = var_110;
        ret_6 = var_1;
        ret_7 = var_1;
        ret_8 = var_111;
        ret_9 = var_112;
        ret_10 = var_113;
        ret_11 = var_1;
        ret_12 = var_1;
        ret_13 = var_1;
        ret_14 = var_1;
        return;
    }
    // inv_le = 1.0 / le                                                                      <L 732>
    var_115 = wp::div(var_114, var_104);
    // t = evec * inv_le                                                                      <L 733>
    var_116 = wp::mul(var_103, var_115);
    // sgn = 1.0 if side == 1 else -1.0                                                       <L 734>
    var_118 = (var_side == var_117);
    if (var_118) {
    }
    else {
    }
    var_121 = wp::where(var_118, var_119, var_120);
    // w0 = 0.0                                                                               <L 736>
    // w1 = 0.0                                                                               <L 737>
    // dvec = z3                                                                              <L 738>
    var_124 = wp::copy(var_1);
    // if vert[side] >= 0:                                                                    <L 739>
    var_125 = wp::extract(var_vert, var_side);
    var_127 = (var_125 >= var_126);
    if (var_127) {
        // w1 = 1.0 if vert[side] == ev1 else 0.0                                             <L 740>
        var_128 = wp::extract(var_vert, var_side);
        var_129 = (var_128 == var_69);
        if (var_129) {
        }
        else {
        }
        var_132 = wp::where(var_129, var_130, var_131);
        // w0 = 1.0 - w1                                                                      <L 741>
        var_134 = wp::sub(var_133, var_132);
        // xk = x1 if w1 > 0.0 else x0                                                        <L 742>
        var_136 = (var_132 > var_135);
        if (var_136) {
        }
        else {
        }
        var_137 = wp::where(var_136, var_100, var_95);
        // dvec = con_pos - xk                                                                <L 743>
        var_138 = wp::sub(var_con_pos, var_137);
        // other_geom = geom[1 - side]                                                        <L 744>
        var_140 = wp::sub(var_139, var_side);
        var_141 = wp::extract(var_geom, var_140);
        // if other_geom >= 0 and geom_type[other_geom] == int(GeomType.PLANE):               <L 745>
        var_144 = (var_141 >= var_143);
        var_142 = var_144;
        if (var_142) {
            var_145 = wp::address(var_geom_type, var_141);
            var_148 = wp::int(var_147);
            var_151 = wp::load(var_145, var_geom_type, var_150);
            var_149 = (var_151 == var_148);
            var_142 = var_142 && var_149;
        }
        if (var_142) {
            // dvec = dvec + (0.5 * sgn * con_dist) * con_normal                              <L 746>
            var_153 = wp::mul(var_152, var_121);
            var_154 = wp::mul(var_153, var_con_dist);
            var_155 = wp::mul(var_154, var_con_normal);
            var_156 = wp::add(var_138, var_155);
        }
        var_157 = wp::where(var_142, var_156, var_138);
    }
    else {
        // ap = con_pos - x0                                                                  <L 748>
        var_158 = wp::sub(var_con_pos, var_95);
        // w1 = wp.clamp(wp.dot(ap, t) * inv_le, 0.0, 1.0)                                    <L 749>
        var_159 = wp::dot(var_158, var_116);
        var_160 = wp::mul(var_159, var_115);
        var_163 = wp::clamp(var_160, var_161, var_162);
        // w0 = 1.0 - w1                                                                      <L 750>
        var_165 = wp::sub(var_164, var_163);
        // p_axis = w0 * x0 + w1 * x1                                                         <L 751>
        var_166 = wp::mul(var_165, var_95);
        var_167 = wp::mul(var_163, var_100);
        var_168 = wp::add(var_166, var_167);
        // dvec = con_pos - p_axis                                                            <L 752>
        var_169 = wp::sub(var_con_pos, var_168);
    }
    var_170 = wp::where(var_127, var_134, var_165);
    var_171 = wp::where(var_127, var_132, var_163);
    var_172 = wp::where(var_127, var_157, var_169);
    // r_perp = dvec - wp.dot(dvec, t) * t                                                    <L 755>
    var_173 = wp::dot(var_172, var_116);
    var_174 = wp::mul(var_173, var_116);
    var_175 = wp::sub(var_172, var_174);
    // t_cross_r = wp.cross(t, r_perp)                                                        <L 756>
    var_176 = wp::cross(var_116, var_175);
    // jnt_e, sgn_chain = rod_edge_twist_jnt(                                                 <L 758>
    // flex_elemadr,                                                                          <L 759>
    // flex_elemnum,                                                                          <L 760>
    // flex_rod_edgeadr,                                                                      <L 761>
    // flex_rod_edgenum,                                                                      <L 762>
    // flex_rodedge_jnt,                                                                      <L 763>
    // flex_elem_rodedge,                                                                     <L 764>
    // f,                                                                                     <L 765>
    // elem_id,                                                                               <L 766>
    rod_edge_twist_jnt_0(var_flex_elemadr, var_flex_elemnum, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_jnt, var_flex_elem_rodedge, var_2, var_39, var_177, var_178);
    // dof_twist = jnt_dofadr[jnt_e] if jnt_e >= 0 else -1                                    <L 768>
    var_180 = (var_177 >= var_179);
    if (var_180) {
        var_181 = wp::address(var_jnt_dofadr, var_177);
        var_184 = wp::load(var_181, var_jnt_dofadr, var_183);
        var_182 = wp::copy(var_184);
    }
    else {
    }
    var_186 = wp::where(var_180, var_182, var_185);
    // tsgn = sgn * sgn_chain                                                                 <L 769>
    var_187 = wp::mul(var_121, var_178);
    // dp_twist = tsgn * t_cross_r                                                            <L 770>
    var_188 = wp::mul(var_187, var_176);
    // dr_twist = tsgn * t                                                                    <L 771>
    var_189 = wp::mul(var_187, var_116);
    // b0 = flex_vertbodyid[va + ev0]                                                         <L 773>
    var_190 = wp::add(var_21, var_63);
    var_191 = wp::address(var_flex_vertbodyid, var_190);
    var_194 = wp::load(var_191, var_flex_vertbodyid, var_193);
    var_192 = wp::copy(var_194);
    // b1 = flex_vertbodyid[va + ev1]                                                         <L 774>
    var_195 = wp::add(var_21, var_69);
    var_196 = wp::address(var_flex_vertbodyid, var_195);
    var_199 = wp::load(var_196, var_flex_vertbodyid, var_198);
    var_197 = wp::copy(var_199);
    // if b0 == b1:                                                                           <L 775>
    var_200 = (var_192 == var_197);
    if (var_200) {
        // return dof_twist, dp_twist, dr_twist, False, -1, -1, z3, z3, 0.0, 0.0, 0.0, z3, z3, z3, z3       <L 776>
        ret_0 = var_186;
        ret_1 = var_188;
        ret_2 = var_189;
        ret_3 = var_201;
        ret_4 = var_202;
        ret_5 = var_203;
        ret_6 = var_1;
        ret_7 = var_1;
        ret_8 = var_204;
        ret_9 = var_205;
        ret_10 = var_206;
        ret_11 = var_1;
        ret_12 = var_1;
        ret_13 = var_1;
        ret_14 = var_1;
        return;
    }
    // c_target = flex_elem_rodedge[flex_elemadr[f] + elem_id][0]                             <L 778>
    var_207 = wp::address(var_flex_elemadr, var_2);
    var_210 = wp::load(var_207, var_flex_elemadr, var_209);
    var_208 = wp::add(var_210, var_39);
    var_211 = wp::address(var_flex_elem_rodedge, var_208);
    var_215 = wp::load(var_211, var_flex_elem_rodedge, var_214);
    var_213 = wp::extract(var_215, var_212);
    // g_psi = z3                                                                             <L 779>
    var_216 = wp::copy(var_1);
    // if c_target >= 0:                                                                      <L 780>
    var_218 = (var_213 >= var_217);
    if (var_218) {
        // has_st, t_s, _u_s = rod_edge_state(plastic_in, worldid, flex_plasticadr[f], c_target)       <L 781>
        var_219 = wp::address(var_flex_plasticadr, var_2);
        var_224 = wp::load(var_219, var_flex_plasticadr, var_223);
        rod_edge_state_0(var_plastic_in, var_worldid, var_224, var_213, var_220, var_221, var_222);
        // if has_st:                                                                         <L 782>
        var_225 = wp::copy(var_220);
        if (var_225) {
            // t_chain = sgn_chain * t                                                        <L 783>
            var_226 = wp::mul(var_178, var_116);
            // denom = le * (1.0 + wp.dot(t_s, t_chain))                                      <L 784>
            var_228 = wp::dot(var_221, var_226);
            var_229 = wp::add(var_227, var_228);
            var_230 = wp::mul(var_104, var_229);
            // if denom >= MJ_MINVAL:                                                         <L 785>
            var_231 = (var_230 >= var_105);
            if (var_231) {
                // g_psi = (-1.0 / denom) * wp.cross(t_s, t_chain)                            <L 786>
                var_233 = wp::div(var_232, var_230);
                var_234 = wp::cross(var_221, var_226);
                var_235 = wp::mul(var_233, var_234);
            }
            var_236 = wp::where(var_231, var_235, var_216);
        }
        var_237 = wp::where(var_225, var_236, var_216);
    }
    var_238 = wp::where(var_218, var_237, var_216);
    // return (                                                                               <L 788>
    // dof_twist,                                                                             <L 789>
    // dp_twist,                                                                              <L 790>
    // dr_twist,                                                                              <L 791>
    // True,                                                                                  <L 792>
    // b0,                                                                                    <L 793>
    // b1,                                                                                    <L 794>
    // x0,                                                                                    <L 795>
    // x1,                                                                                    <L 796>
    // w0,                                                                                    <L 797>
    // w1,                                                                                    <L 798>
    // inv_le,                                                                                <L 799>
    // t,                                                                                     <L 800>
    // dvec,                                                                                  <L 801>
    // t_cross_r,                                                                             <L 802>
    // g_psi,                                                                                 <L 803>
    ret_0 = var_186;
    ret_1 = var_188;
    ret_2 = var_189;
    ret_3 = var_239;
    ret_4 = var_192;
    ret_5 = var_197;
    ret_6 = var_95;
    ret_7 = var_100;
    ret_8 = var_170;
    ret_9 = var_171;
    ret_10 = var_115;
    ret_11 = var_116;
    ret_12 = var_172;
    ret_13 = var_176;
    ret_14 = var_238;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:807
static void rod_contact_dof_delta_0(
    wp::vec_t<6, wp::float32> var_dof_axis,
    wp::vec_t<3, wp::float32> var_xk_offset,
    wp::vec_t<3, wp::float32> var_con_minus_xk,
    wp::vec_t<3, wp::float32> var_t,
    wp::vec_t<3, wp::float32> var_dvec,
    wp::vec_t<3, wp::float32> var_t_cross_r,
    wp::vec_t<3, wp::float32> var_g_psi,
    wp::float32 var_sgn_wk,
    wp::float32 var_sgn_esgn,
    wp::float32 var_inv_le,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::vec_t<3, wp::float32> var_2;
    wp::vec_t<3, wp::float32> var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::vec_t<3, wp::float32> var_14;
    wp::vec_t<3, wp::float32> var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::vec_t<3, wp::float32> var_17;
    wp::vec_t<3, wp::float32> var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::vec_t<3, wp::float32> var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::float32 var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::float32 var_24;
    wp::vec_t<3, wp::float32> var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::vec_t<3, wp::float32> var_28;
    wp::vec_t<3, wp::float32> var_29;
    //---------
    // forward
    // def rod_contact_dof_delta(                                                             <L 808>
    // cdof_ang = wp.spatial_top(dof_axis)                                                    <L 826>
    var_0 = wp::spatial_top(var_dof_axis);
    // cdof_lin = wp.spatial_bottom(dof_axis)                                                 <L 827>
    var_1 = wp::spatial_bottom(var_dof_axis);
    // jv = cdof_lin + wp.cross(cdof_ang, xk_offset)                                          <L 828>
    var_2 = wp::cross(var_0, var_xk_offset);
    var_3 = wp::add(var_1, var_2);
    // dpsi = sgn_esgn * wp.dot(g_psi, jv)                                                    <L 829>
    var_4 = wp::dot(var_g_psi, var_3);
    var_5 = wp::mul(var_sgn_esgn, var_4);
    // coeff_t = -sgn_esgn * wp.dot(dvec, jv) * inv_le                                        <L 830>
    var_6 = wp::neg(var_sgn_esgn);
    var_7 = wp::dot(var_dvec, var_3);
    var_8 = wp::mul(var_6, var_7);
    var_9 = wp::mul(var_8, var_inv_le);
    // coeff_j = sgn_esgn * wp.dot(dvec, t) * inv_le                                          <L 831>
    var_10 = wp::dot(var_dvec, var_t);
    var_11 = wp::mul(var_sgn_esgn, var_10);
    var_12 = wp::mul(var_11, var_inv_le);
    // dp = -sgn_wk * wp.cross(cdof_ang, con_minus_xk) + coeff_t * t + coeff_j * jv + dpsi * t_cross_r       <L 832>
    var_13 = wp::neg(var_sgn_wk);
    var_14 = wp::cross(var_0, var_con_minus_xk);
    var_15 = wp::mul(var_13, var_14);
    var_16 = wp::mul(var_9, var_t);
    var_17 = wp::add(var_15, var_16);
    var_18 = wp::mul(var_12, var_3);
    var_19 = wp::add(var_17, var_18);
    var_20 = wp::mul(var_5, var_t_cross_r);
    var_21 = wp::add(var_19, var_20);
    // dr = -sgn_wk * cdof_ang + (sgn_esgn * inv_le) * wp.cross(t, jv) + dpsi * t             <L 833>
    var_22 = wp::neg(var_sgn_wk);
    var_23 = wp::mul(var_22, var_0);
    var_24 = wp::mul(var_sgn_esgn, var_inv_le);
    var_25 = wp::cross(var_t, var_3);
    var_26 = wp::mul(var_24, var_25);
    var_27 = wp::add(var_23, var_26);
    var_28 = wp::mul(var_5, var_t);
    var_29 = wp::add(var_27, var_28);
    // return dp, dr                                                                          <L 834>
    ret_0 = var_21;
    ret_1 = var_29;
    return;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:998
static void actuator_target_damping_0(
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_damping,
    wp::array_t<wp::vec_t<2, wp::float32>> var_actuator_dampingpoly,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_objtype,
    wp::int32 var_objid,
    wp::int32 var_actuatorid,
    wp::float32 & ret_0,
    wp::vec_t<2, wp::float32> & ret_1)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::float32 var_1;
    const wp::float32 var_2 = 0.0;
    wp::vec_t<2, wp::float32> var_3;
    const wp::int32 var_4 = 0;
    bool var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 0;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::int32 var_10;
    wp::vec_t<6, wp::float32>* var_11;
    const wp::int32 var_12 = 0;
    wp::float32 var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<6, wp::float32> var_15;
    wp::shape_t* var_16;
    const wp::int32 var_17 = 0;
    wp::int32 var_18;
    wp::shape_t var_19;
    wp::int32 var_20;
    wp::float32* var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 2;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::shape_t* var_26;
    const wp::int32 var_27 = 0;
    wp::int32 var_28;
    wp::shape_t var_29;
    wp::int32 var_30;
    wp::vec_t<2, wp::float32>* var_31;
    wp::vec_t<2, wp::float32> var_32;
    const wp::int32 var_33 = 2;
    wp::vec_t<2, wp::float32> var_34;
    wp::vec_t<2, wp::float32> var_35;
    const wp::int32 var_36 = -1;
    bool var_37;
    wp::shape_t* var_38;
    const wp::int32 var_39 = 0;
    wp::int32 var_40;
    wp::shape_t var_41;
    wp::range_t var_42;
    wp::int32 var_43;
    bool var_44;
    bool var_45;
    wp::shape_t* var_46;
    const wp::int32 var_47 = 0;
    wp::int32 var_48;
    wp::shape_t var_49;
    wp::int32 var_50;
    wp::vec_t<6, wp::float32>* var_51;
    const wp::int32 var_52 = 0;
    wp::float32 var_53;
    const wp::int32 var_54 = 2;
    wp::vec_t<6, wp::float32> var_55;
    wp::shape_t* var_56;
    const wp::int32 var_57 = 0;
    wp::int32 var_58;
    wp::shape_t var_59;
    wp::int32 var_60;
    wp::float32* var_61;
    wp::float32 var_62;
    const wp::int32 var_63 = 2;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::shape_t* var_67;
    const wp::int32 var_68 = 0;
    wp::int32 var_69;
    wp::shape_t var_70;
    wp::int32 var_71;
    wp::vec_t<2, wp::float32>* var_72;
    wp::vec_t<2, wp::float32> var_73;
    const wp::int32 var_74 = 2;
    wp::vec_t<2, wp::float32> var_75;
    wp::vec_t<2, wp::float32> var_76;
    wp::vec_t<2, wp::float32> var_77;
    wp::float32 var_78;
    wp::vec_t<2, wp::float32> var_79;
    wp::float32 var_80;
    //---------
    // forward
    // def actuator_target_damping(                                                           <L 999>
    // damping = float(0.0)                                                                   <L 1017>
    var_1 = wp::float(var_0);
    // dpoly = wp.vec2(0.0)                                                                   <L 1018>
    var_3 = wp::vec_t<2, wp::float32>(var_2);
    // if actuatorid >= 0:                                                                    <L 1021>
    var_5 = (var_actuatorid >= var_4);
    if (var_5) {
        // gear = actuator_gear[worldid % actuator_gear.shape[0], actuatorid][0]              <L 1022>
        var_6 = &(var_actuator_gear.shape);
        var_9 = wp::load(var_6);
        var_8 = wp::extract(var_9, var_7);
        var_10 = wp::mod(var_worldid, var_8);
        var_11 = wp::address(var_actuator_gear, var_10, var_actuatorid);
        var_15 = wp::load(var_11, var_actuator_gear, var_14);
        var_13 = wp::extract(var_15, var_12);
        // damping = actuator_damping[worldid % actuator_damping.shape[0], actuatorid] * gear * gear       <L 1023>
        var_16 = &(var_actuator_damping.shape);
        var_19 = wp::load(var_16);
        var_18 = wp::extract(var_19, var_17);
        var_20 = wp::mod(var_worldid, var_18);
        var_21 = wp::address(var_actuator_damping, var_20, var_actuatorid);
        var_24 = wp::load(var_21, var_actuator_damping, var_23);
        var_22 = wp::mul(var_24, var_13);
        var_25 = wp::mul(var_22, var_13);
        // dpoly = actuator_dampingpoly[worldid % actuator_dampingpoly.shape[0], actuatorid] * gear * gear       <L 1024>
        var_26 = &(var_actuator_dampingpoly.shape);
        var_29 = wp::load(var_26);
        var_28 = wp::extract(var_29, var_27);
        var_30 = wp::mod(var_worldid, var_28);
        var_31 = wp::address(var_actuator_dampingpoly, var_30, var_actuatorid);
        var_34 = wp::load(var_31, var_actuator_dampingpoly, var_33);
        var_32 = wp::mul(var_34, var_13);
        var_35 = wp::mul(var_32, var_13);
    }
    else {
        // elif actuatorid < -1:                                                              <L 1027>
        var_37 = (var_actuatorid < var_36);
        if (var_37) {
            // for k in range(actuator_trntype.shape[0]):                                     <L 1028>
            var_38 = &(var_actuator_trntype.shape);
            var_41 = wp::load(var_38);
            var_40 = wp::extract(var_41, var_39);
            var_42 = wp::range(var_40);
            start_for_0:;
                if (iter_cmp(var_42) == 0) goto end_for_0;
                var_43 = wp::iter_next(var_42);
                // if not _actuator_target(actuator_trntype, actuator_trnid, objtype, objid, k):       <L 1029>
                var_44 = _actuator_target_0(var_actuator_trntype, var_actuator_trnid, var_objtype, var_objid, var_43);
                var_45 = wp::unot(var_44);
                if (var_45) {
                    // continue                                                               <L 1030>
                    goto start_for_0;
                }
                // gear = actuator_gear[worldid % actuator_gear.shape[0], k][0]               <L 1031>
                var_46 = &(var_actuator_gear.shape);
                var_49 = wp::load(var_46);
                var_48 = wp::extract(var_49, var_47);
                var_50 = wp::mod(var_worldid, var_48);
                var_51 = wp::address(var_actuator_gear, var_50, var_43);
                var_55 = wp::load(var_51, var_actuator_gear, var_54);
                var_53 = wp::extract(var_55, var_52);
                // damping += actuator_damping[worldid % actuator_damping.shape[0], k] * gear * gear       <L 1032>
                var_56 = &(var_actuator_damping.shape);
                var_59 = wp::load(var_56);
                var_58 = wp::extract(var_59, var_57);
                var_60 = wp::mod(var_worldid, var_58);
                var_61 = wp::address(var_actuator_damping, var_60, var_43);
                var_64 = wp::load(var_61, var_actuator_damping, var_63);
                var_62 = wp::mul(var_64, var_53);
                var_65 = wp::mul(var_62, var_53);
                var_66 = wp::add(var_1, var_65);
                // dpoly += actuator_dampingpoly[worldid % actuator_dampingpoly.shape[0], k] * gear * gear       <L 1033>
                var_67 = &(var_actuator_dampingpoly.shape);
                var_70 = wp::load(var_67);
                var_69 = wp::extract(var_70, var_68);
                var_71 = wp::mod(var_worldid, var_69);
                var_72 = wp::address(var_actuator_dampingpoly, var_71, var_43);
                var_75 = wp::load(var_72, var_actuator_dampingpoly, var_74);
                var_73 = wp::mul(var_75, var_53);
                var_76 = wp::mul(var_73, var_53);
                var_77 = wp::add(var_3, var_76);
                wp::assign(var_1, var_66);
                wp::assign(var_3, var_77);
                goto start_for_0;
            end_for_0:;
        }
    }
    var_78 = wp::where(var_5, var_25, var_1);
    var_79 = wp::where(var_5, var_35, var_3);
    var_80 = wp::where(var_5, var_13, var_53);
    // return damping, dpoly                                                                  <L 1035>
    ret_0 = var_78;
    ret_1 = var_79;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:948
static wp::float32 _poly_force_0(
    wp::float32 var_linear,
    wp::vec_t<2, wp::float32> var_poly,
    wp::float32 var_x,
    wp::int32 var_flg_odd)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    bool var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 0;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    //---------
    // forward
    // def _poly_force(linear: float, poly: wp.vec2, x: float, flg_odd: int) -> float:        <L 949>
    // x_val = wp.where(flg_odd == 1, wp.abs(x), x)                                           <L 950>
    var_1 = (var_flg_odd == var_0);
    var_2 = wp::abs(var_x);
    var_3 = wp::where(var_1, var_2, var_x);
    // res = linear                                                                           <L 951>
    var_4 = wp::copy(var_linear);
    // res += poly[0] * x_val                                                                 <L 952>
    var_6 = wp::extract(var_poly, var_5);
    var_7 = wp::mul(var_6, var_3);
    var_8 = wp::add(var_4, var_7);
    // res += poly[1] * x_val * x_val                                                         <L 953>
    var_10 = wp::extract(var_poly, var_9);
    var_11 = wp::mul(var_10, var_3);
    var_12 = wp::mul(var_11, var_3);
    var_13 = wp::add(var_8, var_12);
    // return res                                                                             <L 954>
    return var_13;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:471
static void rod_chain_edge_director_0(
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_plasticadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<bool> var_flex_rod_root_clamped,
    wp::array_t<bool> var_flex_rod_tail_clamped,
    wp::array_t<wp::int32> var_flex_rod_edgeadr,
    wp::array_t<wp::int32> var_flex_rod_edgenum,
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_rodedge_vert,
    wp::array_t<wp::float32> var_plastic_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_loc_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_ref_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_tail_loc_in,
    wp::int32 var_worldid,
    wp::int32 var_f,
    wp::int32 var_e,
    wp::vec_t<3, wp::float32> var_t_prev_edge,
    wp::vec_t<3, wp::float32> var_u_prev_edge,
    bool & ret_0,
    bool & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::vec_t<3, wp::float32> & ret_4,
    wp::vec_t<3, wp::float32> & ret_5,
    wp::float32 & ret_6)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    wp::vec_t<3, wp::float32> var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32 var_16;
    wp::vec_t<2, wp::int32>* var_17;
    wp::vec_t<2, wp::int32> var_18;
    const wp::int32 var_19 = 1;
    wp::vec_t<2, wp::int32> var_20;
    const wp::int32 var_21 = 1;
    wp::int32 var_22;
    wp::int32 var_23;
    wp::vec_t<3, wp::float32>* var_24;
    const wp::int32 var_25 = 0;
    wp::int32 var_26;
    wp::int32 var_27;
    wp::vec_t<3, wp::float32>* var_28;
    wp::vec_t<3, wp::float32> var_29;
    const wp::int32 var_30 = 2;
    wp::vec_t<3, wp::float32> var_31;
    const wp::int32 var_32 = 2;
    wp::vec_t<3, wp::float32> var_33;
    wp::float32 var_34;
    const wp::float32 var_35 = 1e-15;
    bool var_36;
    const bool var_37 = false;
    const bool var_38 = false;
    const wp::float32 var_39 = 0.0;
    wp::vec_t<3, wp::float32> var_40;
    bool var_41;
    bool var_42;
    const wp::int32 var_43 = 0;
    bool var_44;
    bool* var_45;
    const wp::int32 var_46 = 1;
    bool var_47;
    bool var_48;
    bool var_49;
    bool* var_50;
    const wp::int32 var_51 = 1;
    bool var_52;
    const wp::int32 var_53 = 0;
    bool var_54;
    const wp::int32 var_55 = 0;
    wp::vec_t<3, wp::float32>* var_56;
    wp::vec_t<3, wp::float32> var_57;
    const wp::int32 var_58 = 3;
    wp::vec_t<3, wp::float32> var_59;
    wp::float32 var_60;
    const wp::float32 var_61 = 0.25;
    bool var_62;
    const bool var_63 = false;
    const bool var_64 = false;
    const wp::float32 var_65 = 0.0;
    const wp::int32 var_66 = 0;
    wp::int32 var_67;
    wp::int32 var_68;
    wp::int32* var_69;
    wp::int32 var_70;
    const wp::int32 var_71 = 1;
    wp::int32 var_72;
    wp::mat_t<3, 3, wp::float32>* var_73;
    wp::mat_t<3, 3, wp::float32> var_74;
    const wp::int32 var_75 = 2;
    wp::mat_t<3, 3, wp::float32> var_76;
    wp::vec_t<3, wp::float32> var_77;
    const wp::int32 var_78 = 1;
    wp::vec_t<3, wp::float32>* var_79;
    wp::vec_t<3, wp::float32> var_80;
    const wp::int32 var_81 = 3;
    wp::vec_t<3, wp::float32> var_82;
    const wp::int32 var_83 = 0;
    wp::vec_t<3, wp::float32>* var_84;
    wp::vec_t<3, wp::float32> var_85;
    const wp::int32 var_86 = 3;
    wp::vec_t<3, wp::float32> var_87;
    wp::float32 var_88;
    const wp::float32 var_89 = 0.25;
    bool var_90;
    const bool var_91 = false;
    const bool var_92 = false;
    const wp::float32 var_93 = 0.0;
    const wp::int32 var_94 = 1;
    wp::int32 var_95;
    wp::int32 var_96;
    wp::int32* var_97;
    wp::int32 var_98;
    const wp::int32 var_99 = 1;
    wp::int32 var_100;
    wp::mat_t<3, 3, wp::float32>* var_101;
    wp::mat_t<3, 3, wp::float32> var_102;
    const wp::int32 var_103 = 2;
    wp::mat_t<3, 3, wp::float32> var_104;
    wp::vec_t<3, wp::float32> var_105;
    const wp::int32 var_106 = 1;
    wp::vec_t<3, wp::float32>* var_107;
    wp::vec_t<3, wp::float32> var_108;
    const wp::int32 var_109 = 3;
    wp::vec_t<3, wp::float32> var_110;
    wp::vec_t<3, wp::float32> var_111;
    wp::int32 var_112;
    wp::mat_t<3, 3, wp::float32> var_113;
    wp::vec_t<3, wp::float32> var_114;
    wp::vec_t<3, wp::float32> var_115;
    bool var_116;
    wp::vec_t<3, wp::float32> var_117;
    wp::vec_t<3, wp::float32> var_118;
    bool var_119;
    const bool var_120 = false;
    const bool var_121 = false;
    const wp::float32 var_122 = 0.0;
    const bool var_123 = true;
    const bool var_124 = true;
    wp::int32* var_125;
    bool var_126;
    wp::vec_t<3, wp::float32> var_127;
    wp::vec_t<3, wp::float32> var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    bool var_131;
    bool var_132;
    wp::vec_t<3, wp::float32> var_133;
    wp::vec_t<3, wp::float32> var_134;
    bool var_135;
    const bool var_136 = true;
    const bool var_137 = true;
    bool var_138;
    wp::vec_t<3, wp::float32> var_139;
    wp::vec_t<3, wp::float32> var_140;
    const bool var_141 = false;
    bool var_142;
    wp::vec_t<3, wp::float32> var_143;
    wp::vec_t<3, wp::float32> var_144;
    const wp::int32 var_145 = 0;
    bool var_146;
    bool var_147;
    wp::vec_t<3, wp::float32> var_148;
    wp::vec_t<3, wp::float32> var_149;
    const wp::int32 var_150 = 0;
    wp::vec_t<3, wp::float32>* var_151;
    wp::vec_t<3, wp::float32> var_152;
    const wp::int32 var_153 = 3;
    wp::vec_t<3, wp::float32> var_154;
    const wp::int32 var_155 = 1;
    wp::vec_t<3, wp::float32>* var_156;
    wp::vec_t<3, wp::float32> var_157;
    const wp::int32 var_158 = 3;
    wp::vec_t<3, wp::float32> var_159;
    wp::float32 var_160;
    const wp::float32 var_161 = 0.25;
    bool var_162;
    bool var_163;
    wp::vec_t<3, wp::float32> var_164;
    wp::vec_t<3, wp::float32> var_165;
    bool var_166;
    wp::vec_t<3, wp::float32> var_167;
    wp::vec_t<3, wp::float32> var_168;
    bool var_169;
    wp::vec_t<3, wp::float32> var_170;
    wp::vec_t<3, wp::float32> var_171;
    bool var_172;
    wp::vec_t<3, wp::float32> var_173;
    wp::vec_t<3, wp::float32> var_174;
    wp::vec_t<3, wp::float32> var_175;
    wp::vec_t<3, wp::float32> var_176;
    const bool var_177 = true;
    const bool var_178 = false;
    //---------
    // forward
    // def rod_chain_edge_director(                                                           <L 472>
    // z3 = wp.vec3(0.0)                                                                      <L 501>
    var_1 = wp::vec_t<3, wp::float32>(var_0);
    // eadr = flex_rod_edgeadr[f]                                                             <L 502>
    var_2 = wp::address(var_flex_rod_edgeadr, var_f);
    var_5 = wp::load(var_2, var_flex_rod_edgeadr, var_4);
    var_3 = wp::copy(var_5);
    // nedge = flex_rod_edgenum[f]                                                            <L 503>
    var_6 = wp::address(var_flex_rod_edgenum, var_f);
    var_9 = wp::load(var_6, var_flex_rod_edgenum, var_8);
    var_7 = wp::copy(var_9);
    // nhinge = nedge - 1                                                                     <L 504>
    var_11 = wp::sub(var_7, var_10);
    // va = flex_vertadr[f]                                                                   <L 505>
    var_12 = wp::address(var_flex_vertadr, var_f);
    var_15 = wp::load(var_12, var_flex_vertadr, var_14);
    var_13 = wp::copy(var_15);
    // verts_e = flex_rodedge_vert[eadr + e]                                                  <L 506>
    var_16 = wp::add(var_3, var_e);
    var_17 = wp::address(var_flex_rodedge_vert, var_16);
    var_20 = wp::load(var_17, var_flex_rodedge_vert, var_19);
    var_18 = wp::copy(var_20);
    // de = flexvert_xpos_in[worldid, va + verts_e[1]] - flexvert_xpos_in[worldid, va + verts_e[0]]       <L 507>
    var_22 = wp::extract(var_18, var_21);
    var_23 = wp::add(var_13, var_22);
    var_24 = wp::address(var_flexvert_xpos_in, var_worldid, var_23);
    var_26 = wp::extract(var_18, var_25);
    var_27 = wp::add(var_13, var_26);
    var_28 = wp::address(var_flexvert_xpos_in, var_worldid, var_27);
    var_31 = wp::load(var_24, var_flexvert_xpos_in, var_30);
    var_33 = wp::load(var_28, var_flexvert_xpos_in, var_32);
    var_29 = wp::sub(var_31, var_33);
    // le = wp.length(de)                                                                     <L 508>
    var_34 = wp::length(var_29);
    // if le < MJ_MINVAL:                                                                     <L 509>
    var_36 = (var_34 < var_35);
    if (var_36) {
        // return False, False, z3, z3, z3, z3, 0.0                                           <L 510>
        ret_0 = var_37;
        ret_1 = var_38;
        ret_2 = var_1;
        ret_3 = var_1;
        ret_4 = var_1;
        ret_5 = var_1;
        ret_6 = var_39;
        return;
    }
    // te = de / le                                                                           <L 511>
    var_40 = wp::div(var_29, var_34);
    // if (e == 0 and flex_rod_root_clamped[f]) or (e == nhinge and flex_rod_tail_clamped[f]):       <L 513>
    var_44 = (var_e == var_43);
    var_42 = var_44;
    if (var_42) {
        var_45 = wp::address(var_flex_rod_root_clamped, var_f);
        var_47 = wp::load(var_45, var_flex_rod_root_clamped, var_46);
        var_42 = var_42 && var_47;
    }
    var_41 = var_42;
    if (!var_41) {
        var_49 = (var_e == var_11);
        var_48 = var_49;
        if (var_48) {
            var_50 = wp::address(var_flex_rod_tail_clamped, var_f);
            var_52 = wp::load(var_50, var_flex_rod_tail_clamped, var_51);
            var_48 = var_48 && var_52;
        }
        var_41 = var_41 || var_48;
    }
    if (var_41) {
        // if e == 0:                                                                         <L 514>
        var_54 = (var_e == var_53);
        if (var_54) {
            // tc_loc = flex_rod_frame0_loc_in[worldid, f, 0]                                 <L 515>
            var_56 = wp::address(var_flex_rod_frame0_loc_in, var_worldid, var_f, var_55);
            var_59 = wp::load(var_56, var_flex_rod_frame0_loc_in, var_58);
            var_57 = wp::copy(var_59);
            // if wp.dot(tc_loc, tc_loc) < 0.25:                                              <L 516>
            var_60 = wp::dot(var_57, var_57);
            var_62 = (var_60 < var_61);
            if (var_62) {
                // return False, False, z3, z3, z3, z3, 0.0                                   <L 517>
                ret_0 = var_63;
                ret_1 = var_64;
                ret_2 = var_1;
                ret_3 = var_1;
                ret_4 = var_1;
                ret_5 = var_1;
                ret_6 = var_65;
                return;
            }
            // bc = flex_vertbodyid[va + verts_e[0]]                                          <L 518>
            var_67 = wp::extract(var_18, var_66);
            var_68 = wp::add(var_13, var_67);
            var_69 = wp::address(var_flex_vertbodyid, var_68);
            var_72 = wp::load(var_69, var_flex_vertbodyid, var_71);
            var_70 = wp::copy(var_72);
            // R_bc = xmat_in[worldid, bc]                                                    <L 519>
            var_73 = wp::address(var_xmat_in, var_worldid, var_70);
            var_76 = wp::load(var_73, var_xmat_in, var_75);
            var_74 = wp::copy(var_76);
            // tc = R_bc @ tc_loc                                                             <L 520>
            var_77 = wp::mul(var_74, var_57);
            // uc = R_bc @ flex_rod_frame0_loc_in[worldid, f, 1]                              <L 521>
            var_79 = wp::address(var_flex_rod_frame0_loc_in, var_worldid, var_f, var_78);
            var_82 = wp::load(var_79, var_flex_rod_frame0_loc_in, var_81);
            var_80 = wp::mul(var_74, var_82);
        }
        else {
            // tc_loc = flex_rod_tail_loc_in[worldid, f, 0]                                   <L 523>
            var_84 = wp::address(var_flex_rod_tail_loc_in, var_worldid, var_f, var_83);
            var_87 = wp::load(var_84, var_flex_rod_tail_loc_in, var_86);
            var_85 = wp::copy(var_87);
            // if wp.dot(tc_loc, tc_loc) < 0.25:                                              <L 524>
            var_88 = wp::dot(var_85, var_85);
            var_90 = (var_88 < var_89);
            if (var_90) {
                // return False, False, z3, z3, z3, z3, 0.0                                   <L 525>
                ret_0 = var_91;
                ret_1 = var_92;
                ret_2 = var_1;
                ret_3 = var_1;
                ret_4 = var_1;
                ret_5 = var_1;
                ret_6 = var_93;
                return;
            }
            // bc = flex_vertbodyid[va + verts_e[1]]                                          <L 526>
            var_95 = wp::extract(var_18, var_94);
            var_96 = wp::add(var_13, var_95);
            var_97 = wp::address(var_flex_vertbodyid, var_96);
            var_100 = wp::load(var_97, var_flex_vertbodyid, var_99);
            var_98 = wp::copy(var_100);
            // R_bc = xmat_in[worldid, bc]                                                    <L 527>
            var_101 = wp::address(var_xmat_in, var_worldid, var_98);
            var_104 = wp::load(var_101, var_xmat_in, var_103);
            var_102 = wp::copy(var_104);
            // tc = R_bc @ tc_loc                                                             <L 528>
            var_105 = wp::mul(var_102, var_85);
            // uc = R_bc @ flex_rod_tail_loc_in[worldid, f, 1]                                <L 529>
            var_107 = wp::address(var_flex_rod_tail_loc_in, var_worldid, var_f, var_106);
            var_110 = wp::load(var_107, var_flex_rod_tail_loc_in, var_109);
            var_108 = wp::mul(var_102, var_110);
        }
        var_111 = wp::where(var_54, var_57, var_85);
        var_112 = wp::where(var_54, var_70, var_98);
        var_113 = wp::where(var_54, var_74, var_102);
        var_114 = wp::where(var_54, var_77, var_105);
        var_115 = wp::where(var_54, var_80, var_108);
        // ok_pt, ue, ve = rod_parallel_transport(tc, te, uc)                                 <L 530>
        rod_parallel_transport_0(var_114, var_40, var_115, var_116, var_117, var_118);
        // if not ok_pt:                                                                      <L 531>
        var_119 = wp::unot(var_116);
        if (var_119) {
            // return False, False, z3, z3, z3, z3, 0.0                                       <L 532>
            ret_0 = var_120;
            ret_1 = var_121;
            ret_2 = var_1;
            ret_3 = var_1;
            ret_4 = var_1;
            ret_5 = var_1;
            ret_6 = var_122;
            return;
        }
        // return True, True, tc, te, ue, ve, le                                              <L 533>
        ret_0 = var_123;
        ret_1 = var_124;
        ret_2 = var_114;
        ret_3 = var_40;
        ret_4 = var_117;
        ret_5 = var_118;
        ret_6 = var_34;
        return;
    }
    // has_st, t_s, u_s = rod_edge_state(plastic_in, worldid, flex_plasticadr[f], e)          <L 535>
    var_125 = wp::address(var_flex_plasticadr, var_f);
    var_130 = wp::load(var_125, var_flex_plasticadr, var_129);
    rod_edge_state_0(var_plastic_in, var_worldid, var_130, var_e, var_126, var_127, var_128);
    // if has_st:                                                                             <L 536>
    var_131 = wp::copy(var_126);
    if (var_131) {
        // ok_pt, ue, ve = rod_parallel_transport(t_s, te, u_s)                               <L 537>
        rod_parallel_transport_0(var_127, var_40, var_128, var_132, var_133, var_134);
        // if ok_pt:                                                                          <L 538>
        var_135 = wp::copy(var_132);
        if (var_135) {
            // return True, True, t_s, te, ue, ve, le                                         <L 539>
            ret_0 = var_136;
            ret_1 = var_137;
            ret_2 = var_127;
            ret_3 = var_40;
            ret_4 = var_133;
            ret_5 = var_134;
            ret_6 = var_34;
            return;
        }
    }
    var_138 = wp::where(var_131, var_132, var_116);
    var_139 = wp::where(var_131, var_133, var_117);
    var_140 = wp::where(var_131, var_134, var_118);
    // ok_pt = bool(False)                                                                    <L 541>
    var_142 = bool(var_141);
    // ue = z3                                                                                <L 542>
    var_143 = wp::copy(var_1);
    // ve = z3                                                                                <L 543>
    var_144 = wp::copy(var_1);
    // if e > 0:                                                                              <L 544>
    var_146 = (var_e > var_145);
    if (var_146) {
        // ok_pt, ue, ve = rod_parallel_transport(t_prev_edge, te, u_prev_edge)               <L 545>
        rod_parallel_transport_0(var_t_prev_edge, var_40, var_u_prev_edge, var_147, var_148, var_149);
    }
    else {
        // t0_ref = flex_rod_frame0_ref_in[worldid, f, 0]                                     <L 547>
        var_151 = wp::address(var_flex_rod_frame0_ref_in, var_worldid, var_f, var_150);
        var_154 = wp::load(var_151, var_flex_rod_frame0_ref_in, var_153);
        var_152 = wp::copy(var_154);
        // u0_ref = flex_rod_frame0_ref_in[worldid, f, 1]                                     <L 548>
        var_156 = wp::address(var_flex_rod_frame0_ref_in, var_worldid, var_f, var_155);
        var_159 = wp::load(var_156, var_flex_rod_frame0_ref_in, var_158);
        var_157 = wp::copy(var_159);
        // if wp.dot(t0_ref, t0_ref) > 0.25:                                                  <L 549>
        var_160 = wp::dot(var_152, var_152);
        var_162 = (var_160 > var_161);
        if (var_162) {
            // ok_pt, ue, ve = rod_parallel_transport(t0_ref, te, u0_ref)                     <L 550>
            rod_parallel_transport_0(var_152, var_40, var_157, var_163, var_164, var_165);
        }
        var_166 = wp::where(var_162, var_163, var_142);
        var_167 = wp::where(var_162, var_164, var_143);
        var_168 = wp::where(var_162, var_165, var_144);
    }
    var_169 = wp::where(var_146, var_147, var_166);
    var_170 = wp::where(var_146, var_148, var_167);
    var_171 = wp::where(var_146, var_149, var_168);
    // if not ok_pt:                                                                          <L 551>
    var_172 = wp::unot(var_169);
    if (var_172) {
        // ue, ve = math.orthogonals(te)                                                      <L 552>
        orthogonals_0(var_40, var_173, var_174);
    }
    var_175 = wp::where(var_172, var_173, var_170);
    var_176 = wp::where(var_172, var_174, var_171);
    // return True, False, te, te, ue, ve, le                                                 <L 553>
    ret_0 = var_177;
    ret_1 = var_178;
    ret_2 = var_40;
    ret_3 = var_40;
    ret_4 = var_175;
    ret_5 = var_176;
    ret_6 = var_34;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:1609
static void _rod_hinge_0(
    wp::vec_t<3, wp::float32> var_xa,
    wp::vec_t<3, wp::float32> var_xv,
    wp::vec_t<3, wp::float32> var_xb,
    bool & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::mat_t<3, 3, wp::float32> & ret_2,
    wp::mat_t<3, 3, wp::float32> & ret_3)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    wp::vec_t<3, wp::float32> var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    bool var_7;
    const wp::float32 var_8 = 1e-15;
    bool var_9;
    bool var_10;
    bool var_11;
    const bool var_12 = false;
    const wp::float32 var_13 = 0.0;
    wp::vec_t<3, wp::float32> var_14;
    const wp::float32 var_15 = 0.0;
    wp::mat_t<3, 3, wp::float32> var_16;
    const wp::float32 var_17 = 0.0;
    wp::mat_t<3, 3, wp::float32> var_18;
    const wp::float32 var_19 = 1.0;
    wp::float32 var_20;
    const wp::float32 var_21 = 2.0;
    wp::float32 var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::float32 var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::vec_t<3, wp::float32> var_30;
    const wp::float32 var_31 = -2.0;
    wp::mat_t<3, 3, wp::float32> var_32;
    wp::mat_t<3, 3, wp::float32> var_33;
    wp::mat_t<3, 3, wp::float32> var_34;
    wp::mat_t<3, 3, wp::float32> var_35;
    wp::mat_t<3, 3, wp::float32> var_36;
    const wp::float32 var_37 = 2.0;
    wp::mat_t<3, 3, wp::float32> var_38;
    wp::mat_t<3, 3, wp::float32> var_39;
    wp::mat_t<3, 3, wp::float32> var_40;
    wp::mat_t<3, 3, wp::float32> var_41;
    wp::mat_t<3, 3, wp::float32> var_42;
    const bool var_43 = true;
    //---------
    // forward
    // def _rod_hinge(xa: wp.vec3, xv: wp.vec3, xb: wp.vec3) -> tuple[bool, wp.vec3, wp.mat33, wp.mat33]:       <L 1610>
    // e0 = xv - xa                                                                           <L 1617>
    var_0 = wp::sub(var_xv, var_xa);
    // e1 = xb - xv                                                                           <L 1618>
    var_1 = wp::sub(var_xb, var_xv);
    // l0 = wp.length(e0)                                                                     <L 1619>
    var_2 = wp::length(var_0);
    // l1 = wp.length(e1)                                                                     <L 1620>
    var_3 = wp::length(var_1);
    // denom = l0 * l1 + wp.dot(e0, e1)                                                       <L 1621>
    var_4 = wp::mul(var_2, var_3);
    var_5 = wp::dot(var_0, var_1);
    var_6 = wp::add(var_4, var_5);
    // if l0 < MJ_MINVAL or l1 < MJ_MINVAL or denom < MJ_MINVAL:                              <L 1622>
    var_9 = (var_2 < var_8);
    var_7 = var_9;
    if (!var_7) {
        var_10 = (var_3 < var_8);
        var_7 = var_7 || var_10;
    }
    if (!var_7) {
        var_11 = (var_6 < var_8);
        var_7 = var_7 || var_11;
    }
    if (var_7) {
        // return False, wp.vec3(0.0), wp.mat33(0.0), wp.mat33(0.0)                           <L 1623>
        var_14 = wp::vec_t<3, wp::float32>(var_13);
        var_16 = wp::mat_t<3, 3, wp::float32>(var_15);
        var_18 = wp::mat_t<3, 3, wp::float32>(var_17);
        ret_0 = var_12;
        ret_1 = var_14;
        ret_2 = var_16;
        ret_3 = var_18;
        return;
    }
    // inv_denom = 1.0 / denom                                                                <L 1624>
    var_20 = wp::div(var_19, var_6);
    // kb = (2.0 * inv_denom) * wp.cross(e0, e1)                                              <L 1625>
    var_22 = wp::mul(var_21, var_20);
    var_23 = wp::cross(var_0, var_1);
    var_24 = wp::mul(var_22, var_23);
    // g0 = (l1 / l0) * e0 + e1                                                               <L 1628>
    var_25 = wp::div(var_3, var_2);
    var_26 = wp::mul(var_25, var_0);
    var_27 = wp::add(var_26, var_1);
    // g1 = (l0 / l1) * e1 + e0                                                               <L 1629>
    var_28 = wp::div(var_2, var_3);
    var_29 = wp::mul(var_28, var_1);
    var_30 = wp::add(var_29, var_0);
    // A0 = inv_denom * (-2.0 * wp.skew(e1) - wp.outer(kb, g0))                               <L 1631>
    var_32 = wp::skew(var_1);
    var_33 = wp::mul(var_31, var_32);
    var_34 = wp::outer(var_24, var_27);
    var_35 = wp::sub(var_33, var_34);
    var_36 = wp::mul(var_20, var_35);
    // A1 = inv_denom * (2.0 * wp.skew(e0) - wp.outer(kb, g1))                                <L 1632>
    var_38 = wp::skew(var_0);
    var_39 = wp::mul(var_37, var_38);
    var_40 = wp::outer(var_24, var_30);
    var_41 = wp::sub(var_39, var_40);
    var_42 = wp::mul(var_20, var_41);
    // return True, kb, A0, A1                                                                <L 1633>
    ret_0 = var_43;
    ret_1 = var_24;
    ret_2 = var_36;
    ret_3 = var_42;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:57
static void adj_geom_semiaxes_0(
    wp::vec_t<3, wp::float32> var_size,
    wp::int32 var_geom_type,
    wp::vec_t<3, wp::float32> & adj_size,
    wp::int32 & adj_geom_type,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:46
static void adj__pow2_0(
    wp::float32 var_val,
    wp::float32 & adj_val,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:51
static void adj__pow4_0(
    wp::float32 var_val,
    wp::float32 & adj_val,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:77
static void adj_ellipsoid_max_moment_0(
    wp::vec_t<3, wp::float32> var_size,
    wp::int32 var_dir,
    wp::vec_t<3, wp::float32> & adj_size,
    wp::int32 & adj_dir,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4602
static void adj__flex_vert_mass_0(
    wp::array_t<wp::int32> var_body_weldid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_M_rownnz,
    wp::array_t<wp::int32> var_M_rowadr,
    wp::array_t<wp::float32> var_M_in,
    wp::int32 var_worldid,
    wp::int32 var_gv,
    wp::array_t<wp::int32> & adj_body_weldid,
    wp::array_t<wp::int32> & adj_body_dofnum,
    wp::array_t<wp::int32> & adj_body_dofadr,
    wp::array_t<wp::int32> & adj_flex_vertbodyid,
    wp::array_t<wp::int32> & adj_M_rownnz,
    wp::array_t<wp::int32> & adj_M_rowadr,
    wp::array_t<wp::float32> & adj_M_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_gv,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4625
static void adj__flex_participant_mass_0(
    wp::array_t<wp::int32> var_body_weldid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_flex_dim,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<wp::int32> var_M_rownnz,
    wp::array_t<wp::int32> var_M_rowadr,
    wp::array_t<wp::float32> var_M_in,
    wp::int32 var_worldid,
    wp::int32 var_flex_id,
    wp::int32 var_elem_id,
    wp::int32 var_vert_id,
    wp::float32 var_mmin_in,
    wp::array_t<wp::int32> & adj_body_weldid,
    wp::array_t<wp::int32> & adj_body_dofnum,
    wp::array_t<wp::int32> & adj_body_dofadr,
    wp::array_t<wp::int32> & adj_flex_dim,
    wp::array_t<wp::int32> & adj_flex_vertadr,
    wp::array_t<wp::int32> & adj_flex_elemdataadr,
    wp::array_t<wp::int32> & adj_flex_vertbodyid,
    wp::array_t<wp::int32> & adj_flex_elem,
    wp::array_t<wp::int32> & adj_M_rownnz,
    wp::array_t<wp::int32> & adj_M_rowadr,
    wp::array_t<wp::float32> & adj_M_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_flex_id,
    wp::int32 & adj_elem_id,
    wp::int32 & adj_vert_id,
    wp::float32 & adj_mmin_in,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4686
static void adj__flex_contact_stiffness_0(
    wp::array_t<wp::int32> var_body_weldid,
    wp::array_t<wp::int32> var_body_dofnum,
    wp::array_t<wp::int32> var_body_dofadr,
    wp::array_t<wp::int32> var_flex_dim,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<wp::int32> var_M_rownnz,
    wp::array_t<wp::int32> var_M_rowadr,
    wp::array_t<wp::float32> var_M_in,
    wp::int32 var_worldid,
    wp::int32 var_flex0,
    wp::int32 var_flex1,
    wp::int32 var_elem0,
    wp::int32 var_elem1,
    wp::int32 var_vert0,
    wp::int32 var_vert1,
    wp::array_t<wp::int32> & adj_body_weldid,
    wp::array_t<wp::int32> & adj_body_dofnum,
    wp::array_t<wp::int32> & adj_body_dofadr,
    wp::array_t<wp::int32> & adj_flex_dim,
    wp::array_t<wp::int32> & adj_flex_vertadr,
    wp::array_t<wp::int32> & adj_flex_elemdataadr,
    wp::array_t<wp::int32> & adj_flex_vertbodyid,
    wp::array_t<wp::int32> & adj_flex_elem,
    wp::array_t<wp::int32> & adj_M_rownnz,
    wp::array_t<wp::int32> & adj_M_rowadr,
    wp::array_t<wp::float32> & adj_M_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_flex0,
    wp::int32 & adj_flex1,
    wp::int32 & adj_elem0,
    wp::int32 & adj_elem1,
    wp::int32 & adj_vert0,
    wp::int32 & adj_vert1,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:4751
static void adj__add_con_dof_0(
    wp::int32 var_max_dof,
    wp::int32 var_cid,
    wp::int32 var_dof,
    wp::float32 var_val,
    wp::int32 var_nnz,
    wp::array_t<wp::int32> var_efm_con_dof_out,
    wp::array_t<wp::float32> var_efm_con_val_out,
    wp::int32 & adj_max_dof,
    wp::int32 & adj_cid,
    wp::int32 & adj_dof,
    wp::float32 & adj_val,
    wp::int32 & adj_nnz,
    wp::array_t<wp::int32> & adj_efm_con_dof_out,
    wp::array_t<wp::float32> & adj_efm_con_val_out,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/collision_primitive_core.py:1606
static void adj_tri_weights_0(
    wp::vec_t<3, wp::float32> var_p,
    wp::vec_t<3, wp::float32> var_a,
    wp::vec_t<3, wp::float32> var_b,
    wp::vec_t<3, wp::float32> var_c,
    wp::vec_t<3, wp::float32> & adj_p,
    wp::vec_t<3, wp::float32> & adj_a,
    wp::vec_t<3, wp::float32> & adj_b,
    wp::vec_t<3, wp::float32> & adj_c,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:2167
static void adj__tet_weights_0(
    wp::vec_t<3, wp::float32> var_p,
    wp::vec_t<3, wp::float32> var_x0,
    wp::vec_t<3, wp::float32> var_x1,
    wp::vec_t<3, wp::float32> var_x2,
    wp::vec_t<3, wp::float32> var_x3,
    wp::vec_t<3, wp::float32> & adj_p,
    wp::vec_t<3, wp::float32> & adj_x0,
    wp::vec_t<3, wp::float32> & adj_x1,
    wp::vec_t<3, wp::float32> & adj_x2,
    wp::vec_t<3, wp::float32> & adj_x3,
    wp::vec_t<4, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:2215
static void adj_flex_elem_weights_0(
    wp::array_t<wp::int32> var_flex_dim,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in,
    wp::int32 var_flexid,
    wp::int32 var_elemid,
    wp::vec_t<3, wp::float32> var_pos,
    wp::int32 var_worldid,
    wp::array_t<wp::int32> & adj_flex_dim,
    wp::array_t<wp::int32> & adj_flex_vertadr,
    wp::array_t<wp::int32> & adj_flex_elemdataadr,
    wp::array_t<wp::int32> & adj_flex_elem,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flexvert_xpos_in,
    wp::int32 & adj_flexid,
    wp::int32 & adj_elemid,
    wp::vec_t<3, wp::float32> & adj_pos,
    wp::int32 & adj_worldid,
    wp::vec_t<4, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:225
static void adj_rod_has_twist_0(
    wp::array_t<bool> var_flex_rod_has_twist,
    wp::int32 var_f,
    wp::array_t<bool> & adj_flex_rod_has_twist,
    wp::int32 & adj_f,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:293
static void adj_rod_edge_twist_jnt_0(
    wp::array_t<wp::int32> var_flex_elemadr,
    wp::array_t<wp::int32> var_flex_elemnum,
    wp::array_t<wp::int32> var_flex_rod_edgeadr,
    wp::array_t<wp::int32> var_flex_rod_edgenum,
    wp::array_t<wp::int32> var_flex_rodedge_jnt,
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_elem_rodedge,
    wp::int32 var_f,
    wp::int32 var_elem,
    wp::int32 & ret_0,
    wp::float32 & ret_1,
    wp::array_t<wp::int32> & adj_flex_elemadr,
    wp::array_t<wp::int32> & adj_flex_elemnum,
    wp::array_t<wp::int32> & adj_flex_rod_edgeadr,
    wp::array_t<wp::int32> & adj_flex_rod_edgenum,
    wp::array_t<wp::int32> & adj_flex_rodedge_jnt,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_flex_elem_rodedge,
    wp::int32 & adj_f,
    wp::int32 & adj_elem,
    wp::int32 & adj_ret_0,
    wp::float32 & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:333
static void adj_rod_edge_state_0(
    wp::array_t<wp::float32> var_plastic_in,
    wp::int32 var_worldid,
    wp::int32 var_padr,
    wp::int32 var_c,
    bool & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::array_t<wp::float32> & adj_plastic_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_padr,
    wp::int32 & adj_c,
    bool & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:660
static void adj_rod_contact_side_params_0(
    wp::array_t<wp::int32> var_jnt_dofadr,
    wp::array_t<wp::int32> var_geom_type,
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_elemadr,
    wp::array_t<wp::int32> var_flex_elemnum,
    wp::array_t<wp::int32> var_flex_elemdataadr,
    wp::array_t<wp::int32> var_flex_plasticadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<wp::int32> var_flex_elem,
    wp::array_t<bool> var_flex_rod_has_twist,
    wp::array_t<wp::int32> var_flex_rod_edgeadr,
    wp::array_t<wp::int32> var_flex_rod_edgenum,
    wp::array_t<wp::int32> var_flex_rodedge_jnt,
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_elem_rodedge,
    wp::array_t<wp::int32> var_flex_vert_rodelem,
    wp::array_t<wp::float32> var_plastic_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in,
    wp::int32 var_worldid,
    wp::int32 var_side,
    wp::vec_t<2, wp::int32> var_geom,
    wp::vec_t<2, wp::int32> var_flex,
    wp::vec_t<2, wp::int32> var_elem,
    wp::vec_t<2, wp::int32> var_vert,
    wp::float32 var_con_dist,
    wp::vec_t<3, wp::float32> var_con_pos,
    wp::vec_t<3, wp::float32> var_con_normal,
    wp::int32 & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    bool & ret_3,
    wp::int32 & ret_4,
    wp::int32 & ret_5,
    wp::vec_t<3, wp::float32> & ret_6,
    wp::vec_t<3, wp::float32> & ret_7,
    wp::float32 & ret_8,
    wp::float32 & ret_9,
    wp::float32 & ret_10,
    wp::vec_t<3, wp::float32> & ret_11,
    wp::vec_t<3, wp::float32> & ret_12,
    wp::vec_t<3, wp::float32> & ret_13,
    wp::vec_t<3, wp::float32> & ret_14,
    wp::array_t<wp::int32> & adj_jnt_dofadr,
    wp::array_t<wp::int32> & adj_geom_type,
    wp::array_t<wp::int32> & adj_flex_vertadr,
    wp::array_t<wp::int32> & adj_flex_elemadr,
    wp::array_t<wp::int32> & adj_flex_elemnum,
    wp::array_t<wp::int32> & adj_flex_elemdataadr,
    wp::array_t<wp::int32> & adj_flex_plasticadr,
    wp::array_t<wp::int32> & adj_flex_vertbodyid,
    wp::array_t<wp::int32> & adj_flex_elem,
    wp::array_t<bool> & adj_flex_rod_has_twist,
    wp::array_t<wp::int32> & adj_flex_rod_edgeadr,
    wp::array_t<wp::int32> & adj_flex_rod_edgenum,
    wp::array_t<wp::int32> & adj_flex_rodedge_jnt,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_flex_elem_rodedge,
    wp::array_t<wp::int32> & adj_flex_vert_rodelem,
    wp::array_t<wp::float32> & adj_plastic_in,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flexvert_xpos_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_side,
    wp::vec_t<2, wp::int32> & adj_geom,
    wp::vec_t<2, wp::int32> & adj_flex,
    wp::vec_t<2, wp::int32> & adj_elem,
    wp::vec_t<2, wp::int32> & adj_vert,
    wp::float32 & adj_con_dist,
    wp::vec_t<3, wp::float32> & adj_con_pos,
    wp::vec_t<3, wp::float32> & adj_con_normal,
    wp::int32 & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2,
    bool & adj_ret_3,
    wp::int32 & adj_ret_4,
    wp::int32 & adj_ret_5,
    wp::vec_t<3, wp::float32> & adj_ret_6,
    wp::vec_t<3, wp::float32> & adj_ret_7,
    wp::float32 & adj_ret_8,
    wp::float32 & adj_ret_9,
    wp::float32 & adj_ret_10,
    wp::vec_t<3, wp::float32> & adj_ret_11,
    wp::vec_t<3, wp::float32> & adj_ret_12,
    wp::vec_t<3, wp::float32> & adj_ret_13,
    wp::vec_t<3, wp::float32> & adj_ret_14)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:807
static void adj_rod_contact_dof_delta_0(
    wp::vec_t<6, wp::float32> var_dof_axis,
    wp::vec_t<3, wp::float32> var_xk_offset,
    wp::vec_t<3, wp::float32> var_con_minus_xk,
    wp::vec_t<3, wp::float32> var_t,
    wp::vec_t<3, wp::float32> var_dvec,
    wp::vec_t<3, wp::float32> var_t_cross_r,
    wp::vec_t<3, wp::float32> var_g_psi,
    wp::float32 var_sgn_wk,
    wp::float32 var_sgn_esgn,
    wp::float32 var_inv_le,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<6, wp::float32> & adj_dof_axis,
    wp::vec_t<3, wp::float32> & adj_xk_offset,
    wp::vec_t<3, wp::float32> & adj_con_minus_xk,
    wp::vec_t<3, wp::float32> & adj_t,
    wp::vec_t<3, wp::float32> & adj_dvec,
    wp::vec_t<3, wp::float32> & adj_t_cross_r,
    wp::vec_t<3, wp::float32> & adj_g_psi,
    wp::float32 & adj_sgn_wk,
    wp::float32 & adj_sgn_esgn,
    wp::float32 & adj_inv_le,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:998
static void adj_actuator_target_damping_0(
    wp::array_t<wp::int32> var_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid,
    wp::array_t<wp::float32> var_actuator_damping,
    wp::array_t<wp::vec_t<2, wp::float32>> var_actuator_dampingpoly,
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear,
    wp::int32 var_worldid,
    wp::int32 var_objtype,
    wp::int32 var_objid,
    wp::int32 var_actuatorid,
    wp::float32 & ret_0,
    wp::vec_t<2, wp::float32> & ret_1,
    wp::array_t<wp::int32> & adj_actuator_trntype,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_actuator_trnid,
    wp::array_t<wp::float32> & adj_actuator_damping,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_actuator_dampingpoly,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_actuator_gear,
    wp::int32 & adj_worldid,
    wp::int32 & adj_objtype,
    wp::int32 & adj_objid,
    wp::int32 & adj_actuatorid,
    wp::float32 & adj_ret_0,
    wp::vec_t<2, wp::float32> & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/util_misc.py:948
static void adj__poly_force_0(
    wp::float32 var_linear,
    wp::vec_t<2, wp::float32> var_poly,
    wp::float32 var_x,
    wp::int32 var_flg_odd,
    wp::float32 & adj_linear,
    wp::vec_t<2, wp::float32> & adj_poly,
    wp::float32 & adj_x,
    wp::int32 & adj_flg_odd,
    wp::float32 & adj_ret)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:471
static void adj_rod_chain_edge_director_0(
    wp::array_t<wp::int32> var_flex_vertadr,
    wp::array_t<wp::int32> var_flex_plasticadr,
    wp::array_t<wp::int32> var_flex_vertbodyid,
    wp::array_t<bool> var_flex_rod_root_clamped,
    wp::array_t<bool> var_flex_rod_tail_clamped,
    wp::array_t<wp::int32> var_flex_rod_edgeadr,
    wp::array_t<wp::int32> var_flex_rod_edgenum,
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_rodedge_vert,
    wp::array_t<wp::float32> var_plastic_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_loc_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_ref_in,
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_tail_loc_in,
    wp::int32 var_worldid,
    wp::int32 var_f,
    wp::int32 var_e,
    wp::vec_t<3, wp::float32> var_t_prev_edge,
    wp::vec_t<3, wp::float32> var_u_prev_edge,
    bool & ret_0,
    bool & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & ret_3,
    wp::vec_t<3, wp::float32> & ret_4,
    wp::vec_t<3, wp::float32> & ret_5,
    wp::float32 & ret_6,
    wp::array_t<wp::int32> & adj_flex_vertadr,
    wp::array_t<wp::int32> & adj_flex_plasticadr,
    wp::array_t<wp::int32> & adj_flex_vertbodyid,
    wp::array_t<bool> & adj_flex_rod_root_clamped,
    wp::array_t<bool> & adj_flex_rod_tail_clamped,
    wp::array_t<wp::int32> & adj_flex_rod_edgeadr,
    wp::array_t<wp::int32> & adj_flex_rod_edgenum,
    wp::array_t<wp::vec_t<2, wp::int32>> & adj_flex_rodedge_vert,
    wp::array_t<wp::float32> & adj_plastic_in,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> & adj_xmat_in,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flexvert_xpos_in,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flex_rod_frame0_loc_in,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flex_rod_frame0_ref_in,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_flex_rod_tail_loc_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_f,
    wp::int32 & adj_e,
    wp::vec_t<3, wp::float32> & adj_t_prev_edge,
    wp::vec_t<3, wp::float32> & adj_u_prev_edge,
    bool & adj_ret_0,
    bool & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2,
    wp::vec_t<3, wp::float32> & adj_ret_3,
    wp::vec_t<3, wp::float32> & adj_ret_4,
    wp::vec_t<3, wp::float32> & adj_ret_5,
    wp::float32 & adj_ret_6)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/passive.py:1609
static void adj__rod_hinge_0(
    wp::vec_t<3, wp::float32> var_xa,
    wp::vec_t<3, wp::float32> var_xv,
    wp::vec_t<3, wp::float32> var_xb,
    bool & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::mat_t<3, 3, wp::float32> & ret_2,
    wp::mat_t<3, 3, wp::float32> & ret_3,
    wp::vec_t<3, wp::float32> & adj_xa,
    wp::vec_t<3, wp::float32> & adj_xv,
    wp::vec_t<3, wp::float32> & adj_xb,
    bool & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::mat_t<3, 3, wp::float32> & adj_ret_2,
    wp::mat_t<3, 3, wp::float32> & adj_ret_3)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__fluid_force_1b6cd78c {
    wp::array_t<wp::vec_t<3, wp::float32>> opt_wind;
    wp::array_t<wp::float32> opt_density;
    wp::array_t<wp::float32> opt_viscosity;
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> body_geomnum;
    wp::array_t<wp::int32> body_geomadr;
    wp::array_t<wp::float32> body_mass;
    wp::array_t<wp::vec_t<3, wp::float32>> body_inertia;
    wp::array_t<wp::int32> geom_type;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_size;
    wp::array_t<wp::float32> geom_fluid;
    wp::array_t<bool> body_fluid_ellipsoid;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> ximat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> geom_xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> geom_xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> fluid_applied_out;
};


template <bool wp_linear_contiguous>
static void _fluid_force_1b6cd78c_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__fluid_force_1b6cd78c *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::vec_t<3, wp::float32>> var_opt_wind = _wp_args->opt_wind;
    wp::array_t<wp::float32> var_opt_density = _wp_args->opt_density;
    wp::array_t<wp::float32> var_opt_viscosity = _wp_args->opt_viscosity;
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_body_geomnum = _wp_args->body_geomnum;
    wp::array_t<wp::int32> var_body_geomadr = _wp_args->body_geomadr;
    wp::array_t<wp::float32> var_body_mass = _wp_args->body_mass;
    wp::array_t<wp::vec_t<3, wp::float32>> var_body_inertia = _wp_args->body_inertia;
    wp::array_t<wp::int32> var_geom_type = _wp_args->geom_type;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_size = _wp_args->geom_size;
    wp::array_t<wp::float32> var_geom_fluid = _wp_args->geom_fluid;
    wp::array_t<bool> var_body_fluid_ellipsoid = _wp_args->body_fluid_ellipsoid;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_ximat_in = _wp_args->ximat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_geom_xpos_in = _wp_args->geom_xpos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_geom_xmat_in = _wp_args->geom_xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cvel_in = _wp_args->cvel_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_fluid_applied_out = _wp_args->fluid_applied_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const wp::float32 var_2 = 0.0;
    wp::vec_t<3, wp::float32> var_3;
    const wp::float32 var_4 = 0.0;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<6, wp::float32> var_6;
    const wp::int32 var_7 = 0;
    bool var_8;
    wp::shape_t* var_9;
    const wp::int32 var_10 = 0;
    wp::int32 var_11;
    wp::shape_t var_12;
    wp::int32 var_13;
    wp::float32* var_14;
    wp::float32 var_15;
    const wp::int32 var_16 = 2;
    wp::float32 var_17;
    const wp::float32 var_18 = 1e-15;
    bool var_19;
    wp::shape_t* var_20;
    const wp::int32 var_21 = 0;
    wp::int32 var_22;
    wp::shape_t var_23;
    wp::int32 var_24;
    wp::vec_t<3, wp::float32>* var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 1;
    wp::vec_t<3, wp::float32> var_28;
    wp::shape_t* var_29;
    const wp::int32 var_30 = 0;
    wp::int32 var_31;
    wp::shape_t var_32;
    wp::int32 var_33;
    wp::float32* var_34;
    wp::float32 var_35;
    const wp::int32 var_36 = 1;
    wp::float32 var_37;
    wp::shape_t* var_38;
    const wp::int32 var_39 = 0;
    wp::int32 var_40;
    wp::shape_t var_41;
    wp::int32 var_42;
    wp::float32* var_43;
    wp::float32 var_44;
    const wp::int32 var_45 = 1;
    wp::float32 var_46;
    wp::vec_t<3, wp::float32>* var_47;
    wp::vec_t<3, wp::float32> var_48;
    const wp::int32 var_49 = 2;
    wp::vec_t<3, wp::float32> var_50;
    wp::mat_t<3, 3, wp::float32>* var_51;
    wp::mat_t<3, 3, wp::float32> var_52;
    const wp::int32 var_53 = 2;
    wp::mat_t<3, 3, wp::float32> var_54;
    wp::mat_t<3, 3, wp::float32> var_55;
    wp::vec_t<6, wp::float32>* var_56;
    wp::vec_t<6, wp::float32> var_57;
    const wp::int32 var_58 = 2;
    wp::vec_t<6, wp::float32> var_59;
    wp::vec_t<3, wp::float32> var_60;
    wp::vec_t<3, wp::float32> var_61;
    wp::int32* var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::vec_t<3, wp::float32>* var_65;
    wp::vec_t<3, wp::float32> var_66;
    const wp::int32 var_67 = 2;
    wp::vec_t<3, wp::float32> var_68;
    wp::vec_t<3, wp::float32> var_69;
    wp::vec_t<3, wp::float32> var_70;
    wp::vec_t<3, wp::float32> var_71;
    bool* var_72;
    const wp::int32 var_73 = 1;
    bool var_74;
    const wp::float32 var_75 = 0.0;
    wp::vec_t<3, wp::float32> var_76;
    const wp::float32 var_77 = 0.0;
    wp::vec_t<3, wp::float32> var_78;
    wp::int32* var_79;
    wp::int32 var_80;
    const wp::int32 var_81 = 1;
    wp::int32 var_82;
    wp::int32* var_83;
    wp::int32 var_84;
    const wp::int32 var_85 = 1;
    wp::int32 var_86;
    wp::range_t var_87;
    wp::int32 var_88;
    wp::int32 var_89;
    const wp::int32 var_90 = 0;
    wp::float32* var_91;
    wp::float32 var_92;
    const wp::int32 var_93 = 2;
    wp::float32 var_94;
    const wp::float32 var_95 = 0.0;
    bool var_96;
    wp::shape_t* var_97;
    const wp::int32 var_98 = 0;
    wp::int32 var_99;
    wp::shape_t var_100;
    wp::int32 var_101;
    wp::vec_t<3, wp::float32>* var_102;
    wp::vec_t<3, wp::float32> var_103;
    const wp::int32 var_104 = 2;
    wp::vec_t<3, wp::float32> var_105;
    wp::int32* var_106;
    wp::vec_t<3, wp::float32> var_107;
    const wp::int32 var_108 = 1;
    wp::int32 var_109;
    wp::mat_t<3, 3, wp::float32>* var_110;
    wp::mat_t<3, 3, wp::float32> var_111;
    const wp::int32 var_112 = 2;
    wp::mat_t<3, 3, wp::float32> var_113;
    wp::mat_t<3, 3, wp::float32> var_114;
    wp::vec_t<3, wp::float32>* var_115;
    wp::vec_t<3, wp::float32> var_116;
    const wp::int32 var_117 = 2;
    wp::vec_t<3, wp::float32> var_118;
    wp::vec_t<3, wp::float32> var_119;
    wp::vec_t<3, wp::float32> var_120;
    wp::vec_t<3, wp::float32> var_121;
    wp::vec_t<3, wp::float32> var_122;
    wp::vec_t<3, wp::float32> var_123;
    bool var_124;
    const wp::int32 var_125 = 0;
    wp::float32 var_126;
    const wp::int32 var_127 = 1;
    wp::float32 var_128;
    const wp::int32 var_129 = 2;
    wp::float32 var_130;
    wp::vec_t<3, wp::float32> var_131;
    wp::vec_t<3, wp::float32> var_132;
    wp::vec_t<3, wp::float32> var_133;
    const wp::float32 var_134 = 0.0;
    wp::vec_t<3, wp::float32> var_135;
    const wp::float32 var_136 = 0.0;
    wp::vec_t<3, wp::float32> var_137;
    const wp::float32 var_138 = 0.0;
    bool var_139;
    const wp::int32 var_140 = 6;
    wp::float32* var_141;
    const wp::int32 var_142 = 7;
    wp::float32* var_143;
    const wp::int32 var_144 = 8;
    wp::float32* var_145;
    wp::vec_t<3, wp::float32> var_146;
    const wp::int32 var_147 = 2;
    wp::float32 var_148;
    const wp::int32 var_149 = 2;
    wp::float32 var_150;
    const wp::int32 var_151 = 2;
    wp::float32 var_152;
    const wp::int32 var_153 = 9;
    wp::float32* var_154;
    const wp::int32 var_155 = 10;
    wp::float32* var_156;
    const wp::int32 var_157 = 11;
    wp::float32* var_158;
    wp::vec_t<3, wp::float32> var_159;
    const wp::int32 var_160 = 2;
    wp::float32 var_161;
    const wp::int32 var_162 = 2;
    wp::float32 var_163;
    const wp::int32 var_164 = 2;
    wp::float32 var_165;
    const wp::int32 var_166 = 0;
    wp::float32 var_167;
    wp::float32 var_168;
    const wp::int32 var_169 = 0;
    wp::float32 var_170;
    wp::float32 var_171;
    const wp::int32 var_172 = 1;
    wp::float32 var_173;
    wp::float32 var_174;
    const wp::int32 var_175 = 1;
    wp::float32 var_176;
    wp::float32 var_177;
    const wp::int32 var_178 = 2;
    wp::float32 var_179;
    wp::float32 var_180;
    const wp::int32 var_181 = 2;
    wp::float32 var_182;
    wp::float32 var_183;
    wp::vec_t<3, wp::float32> var_184;
    const wp::int32 var_185 = 0;
    wp::float32 var_186;
    wp::float32 var_187;
    const wp::int32 var_188 = 0;
    wp::float32 var_189;
    wp::float32 var_190;
    const wp::int32 var_191 = 1;
    wp::float32 var_192;
    wp::float32 var_193;
    const wp::int32 var_194 = 1;
    wp::float32 var_195;
    wp::float32 var_196;
    const wp::int32 var_197 = 2;
    wp::float32 var_198;
    wp::float32 var_199;
    const wp::int32 var_200 = 2;
    wp::float32 var_201;
    wp::float32 var_202;
    wp::vec_t<3, wp::float32> var_203;
    wp::vec_t<3, wp::float32> var_204;
    wp::vec_t<3, wp::float32> var_205;
    wp::vec_t<3, wp::float32> var_206;
    wp::vec_t<3, wp::float32> var_207;
    wp::vec_t<3, wp::float32> var_208;
    wp::vec_t<3, wp::float32> var_209;
    wp::vec_t<3, wp::float32> var_210;
    wp::vec_t<3, wp::float32> var_211;
    const wp::int32 var_212 = 5;
    wp::float32* var_213;
    wp::float32 var_214;
    const wp::int32 var_215 = 2;
    wp::float32 var_216;
    const wp::int32 var_217 = 4;
    wp::float32* var_218;
    wp::float32 var_219;
    const wp::int32 var_220 = 2;
    wp::float32 var_221;
    const wp::int32 var_222 = 1;
    wp::float32* var_223;
    wp::float32 var_224;
    const wp::int32 var_225 = 2;
    wp::float32 var_226;
    const wp::int32 var_227 = 2;
    wp::float32* var_228;
    wp::float32 var_229;
    const wp::int32 var_230 = 2;
    wp::float32 var_231;
    const wp::int32 var_232 = 3;
    wp::float32* var_233;
    wp::float32 var_234;
    const wp::int32 var_235 = 2;
    wp::float32 var_236;
    const wp::float32 var_237 = 4.1887902047863905;
    const wp::int32 var_238 = 0;
    wp::float32 var_239;
    wp::float32 var_240;
    const wp::int32 var_241 = 1;
    wp::float32 var_242;
    wp::float32 var_243;
    const wp::int32 var_244 = 2;
    wp::float32 var_245;
    wp::float32 var_246;
    const wp::int32 var_247 = 0;
    wp::float32 var_248;
    const wp::int32 var_249 = 1;
    wp::float32 var_250;
    wp::float32 var_251;
    const wp::int32 var_252 = 2;
    wp::float32 var_253;
    wp::float32 var_254;
    const wp::int32 var_255 = 0;
    wp::float32 var_256;
    const wp::int32 var_257 = 1;
    wp::float32 var_258;
    wp::float32 var_259;
    const wp::int32 var_260 = 2;
    wp::float32 var_261;
    wp::float32 var_262;
    const wp::int32 var_263 = 0;
    wp::float32 var_264;
    const wp::int32 var_265 = 1;
    wp::float32 var_266;
    wp::float32 var_267;
    const wp::int32 var_268 = 2;
    wp::float32 var_269;
    wp::float32 var_270;
    wp::float32 var_271;
    wp::float32 var_272;
    const wp::float32 var_273 = 3.141592653589793;
    wp::float32 var_274;
    wp::float32 var_275;
    wp::float32 var_276;
    bool var_277;
    const wp::float32 var_278 = 1.0;
    wp::float32 var_279;
    const wp::float32 var_280 = 0.0;
    wp::float32 var_281;
    wp::vec_t<3, wp::float32> var_282;
    bool var_283;
    const wp::float32 var_284 = 1.0;
    wp::float32 var_285;
    const wp::float32 var_286 = 0.0;
    wp::float32 var_287;
    wp::vec_t<3, wp::float32> var_288;
    wp::vec_t<3, wp::float32> var_289;
    wp::float32 var_290;
    wp::float32 var_291;
    wp::vec_t<3, wp::float32> var_292;
    const wp::int32 var_293 = 1;
    wp::float32 var_294;
    const wp::int32 var_295 = 2;
    wp::float32 var_296;
    wp::float32 var_297;
    wp::float32 var_298;
    const wp::int32 var_299 = 2;
    wp::float32 var_300;
    const wp::int32 var_301 = 0;
    wp::float32 var_302;
    wp::float32 var_303;
    wp::float32 var_304;
    const wp::int32 var_305 = 0;
    wp::float32 var_306;
    const wp::int32 var_307 = 1;
    wp::float32 var_308;
    wp::float32 var_309;
    wp::float32 var_310;
    const wp::int32 var_311 = 0;
    wp::float32 var_312;
    wp::float32 var_313;
    wp::float32 var_314;
    const wp::int32 var_315 = 1;
    wp::float32 var_316;
    wp::float32 var_317;
    wp::float32 var_318;
    wp::float32 var_319;
    const wp::int32 var_320 = 2;
    wp::float32 var_321;
    wp::float32 var_322;
    wp::float32 var_323;
    wp::float32 var_324;
    bool var_325;
    const wp::float32 var_326 = 1.0;
    wp::float32 var_327;
    const wp::float32 var_328 = 0.0;
    wp::float32 var_329;
    wp::float32 var_330;
    wp::float32 var_331;
    wp::float32 var_332;
    wp::float32 var_333;
    const wp::int32 var_334 = 0;
    wp::float32 var_335;
    wp::float32 var_336;
    const wp::int32 var_337 = 0;
    wp::float32 var_338;
    wp::float32 var_339;
    wp::float32 var_340;
    const wp::int32 var_341 = 1;
    wp::float32 var_342;
    wp::float32 var_343;
    const wp::int32 var_344 = 1;
    wp::float32 var_345;
    wp::float32 var_346;
    wp::float32 var_347;
    wp::float32 var_348;
    const wp::int32 var_349 = 2;
    wp::float32 var_350;
    wp::float32 var_351;
    const wp::int32 var_352 = 2;
    wp::float32 var_353;
    wp::float32 var_354;
    wp::float32 var_355;
    const wp::float32 var_356 = 3.141592653589793;
    wp::float32 var_357;
    wp::float32 var_358;
    wp::float32 var_359;
    wp::float32 var_360;
    wp::float32 var_361;
    bool var_362;
    const wp::float32 var_363 = 1.0;
    wp::float32 var_364;
    const wp::float32 var_365 = 0.0;
    wp::float32 var_366;
    const wp::int32 var_367 = 0;
    wp::float32 var_368;
    wp::float32 var_369;
    const wp::int32 var_370 = 1;
    wp::float32 var_371;
    wp::float32 var_372;
    const wp::int32 var_373 = 2;
    wp::float32 var_374;
    wp::float32 var_375;
    wp::vec_t<3, wp::float32> var_376;
    const wp::float32 var_377 = 0.0;
    wp::vec_t<3, wp::float32> var_378;
    bool var_379;
    const wp::float32 var_380 = 0.0;
    bool var_381;
    const wp::float32 var_382 = 0.0;
    bool var_383;
    bool var_384;
    wp::vec_t<3, wp::float32> var_385;
    wp::float32 var_386;
    wp::float32 var_387;
    wp::float32 var_388;
    wp::vec_t<3, wp::float32> var_389;
    wp::vec_t<3, wp::float32> var_390;
    wp::vec_t<3, wp::float32> var_391;
    const wp::float32 var_392 = 0.6666666666666666;
    const wp::int32 var_393 = 0;
    wp::float32 var_394;
    const wp::int32 var_395 = 1;
    wp::float32 var_396;
    wp::float32 var_397;
    const wp::int32 var_398 = 2;
    wp::float32 var_399;
    wp::float32 var_400;
    wp::float32 var_401;
    const wp::float32 var_402 = 9.42477796076938;
    wp::float32 var_403;
    const wp::float32 var_404 = 3.141592653589793;
    wp::float32 var_405;
    wp::float32 var_406;
    wp::float32 var_407;
    const wp::float32 var_408 = 1.6755160819145563;
    wp::float32 var_409;
    wp::float32 var_410;
    wp::float32 var_411;
    const wp::int32 var_412 = 0;
    wp::float32 var_413;
    const wp::int32 var_414 = 1;
    wp::float32 var_415;
    const wp::int32 var_416 = 2;
    wp::float32 var_417;
    const wp::int32 var_418 = 0;
    wp::float32 var_419;
    wp::float32 var_420;
    wp::float32 var_421;
    wp::float32 var_422;
    wp::float32 var_423;
    wp::float32 var_424;
    const wp::int32 var_425 = 1;
    wp::float32 var_426;
    wp::float32 var_427;
    wp::float32 var_428;
    wp::float32 var_429;
    wp::float32 var_430;
    wp::float32 var_431;
    const wp::int32 var_432 = 2;
    wp::float32 var_433;
    wp::float32 var_434;
    wp::float32 var_435;
    wp::float32 var_436;
    wp::float32 var_437;
    wp::float32 var_438;
    wp::vec_t<3, wp::float32> var_439;
    wp::float32 var_440;
    wp::float32 var_441;
    wp::float32 var_442;
    wp::float32 var_443;
    wp::float32 var_444;
    wp::float32 var_445;
    wp::float32 var_446;
    wp::float32 var_447;
    wp::float32 var_448;
    wp::float32 var_449;
    wp::float32 var_450;
    wp::float32 var_451;
    wp::vec_t<3, wp::float32> var_452;
    wp::vec_t<3, wp::float32> var_453;
    wp::vec_t<3, wp::float32> var_454;
    wp::vec_t<3, wp::float32> var_455;
    wp::vec_t<3, wp::float32> var_456;
    wp::vec_t<3, wp::float32> var_457;
    wp::vec_t<3, wp::float32> var_458;
    wp::vec_t<3, wp::float32> var_459;
    wp::vec_t<3, wp::float32> var_460;
    wp::vec_t<3, wp::float32> var_461;
    wp::vec_t<3, wp::float32> var_462;
    wp::vec_t<3, wp::float32> var_463;
    wp::vec_t<3, wp::float32> var_464;
    wp::vec_t<3, wp::float32> var_465;
    wp::vec_t<3, wp::float32> var_466;
    wp::vec_t<6, wp::float32> var_467;
    const wp::int32 var_468 = 1;
    bool var_469;
    wp::vec_t<3, wp::float32> var_470;
    wp::vec_t<3, wp::float32> var_471;
    bool var_472;
    const wp::int32 var_473 = 0;
    wp::float32 var_474;
    const wp::int32 var_475 = 1;
    wp::float32 var_476;
    const wp::int32 var_477 = 2;
    wp::float32 var_478;
    wp::vec_t<3, wp::float32> var_479;
    wp::vec_t<3, wp::float32> var_480;
    wp::vec_t<3, wp::float32> var_481;
    const wp::float32 var_482 = 0.0;
    wp::vec_t<3, wp::float32> var_483;
    const wp::float32 var_484 = 0.0;
    wp::vec_t<3, wp::float32> var_485;
    const wp::float32 var_486 = 0.0;
    bool var_487;
    const wp::float32 var_488 = 0.0;
    bool var_489;
    bool var_490;
    wp::shape_t* var_491;
    const wp::int32 var_492 = 0;
    wp::int32 var_493;
    wp::shape_t var_494;
    wp::int32 var_495;
    wp::vec_t<3, wp::float32>* var_496;
    wp::vec_t<3, wp::float32> var_497;
    const wp::int32 var_498 = 2;
    wp::vec_t<3, wp::float32> var_499;
    wp::shape_t* var_500;
    const wp::int32 var_501 = 0;
    wp::int32 var_502;
    wp::shape_t var_503;
    wp::int32 var_504;
    wp::float32* var_505;
    wp::float32 var_506;
    const wp::int32 var_507 = 2;
    wp::float32 var_508;
    const wp::float32 var_509 = 6.0;
    wp::float32 var_510;
    const wp::int32 var_511 = 1;
    wp::float32 var_512;
    const wp::int32 var_513 = 2;
    wp::float32 var_514;
    wp::float32 var_515;
    const wp::int32 var_516 = 0;
    wp::float32 var_517;
    wp::float32 var_518;
    wp::float32 var_519;
    wp::float32 var_520;
    wp::float32 var_521;
    const wp::int32 var_522 = 0;
    wp::float32 var_523;
    const wp::int32 var_524 = 2;
    wp::float32 var_525;
    wp::float32 var_526;
    const wp::int32 var_527 = 1;
    wp::float32 var_528;
    wp::float32 var_529;
    wp::float32 var_530;
    wp::float32 var_531;
    wp::float32 var_532;
    const wp::int32 var_533 = 0;
    wp::float32 var_534;
    const wp::int32 var_535 = 1;
    wp::float32 var_536;
    wp::float32 var_537;
    const wp::int32 var_538 = 2;
    wp::float32 var_539;
    wp::float32 var_540;
    wp::float32 var_541;
    wp::float32 var_542;
    wp::float32 var_543;
    wp::float32 var_544;
    bool var_545;
    wp::float32 var_546;
    wp::float32 var_547;
    const wp::float32 var_548 = 3.0;
    wp::float32 var_549;
    wp::vec_t<3, wp::float32> var_550;
    const wp::float32 var_551 = 3.0;
    wp::float32 var_552;
    wp::vec_t<3, wp::float32> var_553;
    const wp::float32 var_554 = 3.141592653589793;
    wp::vec_t<3, wp::float32> var_555;
    wp::vec_t<3, wp::float32> var_556;
    const wp::float32 var_557 = -3.0;
    wp::vec_t<3, wp::float32> var_558;
    wp::vec_t<3, wp::float32> var_559;
    const wp::float32 var_560 = 3.141592653589793;
    wp::vec_t<3, wp::float32> var_561;
    wp::vec_t<3, wp::float32> var_562;
    wp::vec_t<3, wp::float32> var_563;
    wp::vec_t<3, wp::float32> var_564;
    bool var_565;
    const wp::float32 var_566 = 0.5;
    wp::float32 var_567;
    wp::float32 var_568;
    wp::float32 var_569;
    const wp::int32 var_570 = 0;
    wp::float32 var_571;
    wp::float32 var_572;
    wp::float32 var_573;
    const wp::int32 var_574 = 0;
    wp::float32 var_575;
    wp::float32 var_576;
    const wp::float32 var_577 = 0.5;
    wp::float32 var_578;
    wp::float32 var_579;
    wp::float32 var_580;
    const wp::int32 var_581 = 1;
    wp::float32 var_582;
    wp::float32 var_583;
    wp::float32 var_584;
    const wp::int32 var_585 = 1;
    wp::float32 var_586;
    wp::float32 var_587;
    const wp::float32 var_588 = 0.5;
    wp::float32 var_589;
    wp::float32 var_590;
    wp::float32 var_591;
    const wp::int32 var_592 = 2;
    wp::float32 var_593;
    wp::float32 var_594;
    wp::float32 var_595;
    const wp::int32 var_596 = 2;
    wp::float32 var_597;
    wp::float32 var_598;
    wp::vec_t<3, wp::float32> var_599;
    wp::vec_t<3, wp::float32> var_600;
    const wp::float32 var_601 = 64.0;
    wp::float32 var_602;
    const wp::float32 var_603 = 4.0;
    wp::float32 var_604;
    const wp::float32 var_605 = 4.0;
    wp::float32 var_606;
    const wp::float32 var_607 = 4.0;
    wp::float32 var_608;
    wp::float32 var_609;
    wp::float32 var_610;
    const wp::int32 var_611 = 0;
    wp::float32 var_612;
    wp::float32 var_613;
    wp::float32 var_614;
    const wp::int32 var_615 = 0;
    wp::float32 var_616;
    wp::float32 var_617;
    wp::float32 var_618;
    wp::float32 var_619;
    wp::float32 var_620;
    const wp::int32 var_621 = 1;
    wp::float32 var_622;
    wp::float32 var_623;
    wp::float32 var_624;
    const wp::int32 var_625 = 1;
    wp::float32 var_626;
    wp::float32 var_627;
    wp::float32 var_628;
    wp::float32 var_629;
    wp::float32 var_630;
    const wp::int32 var_631 = 2;
    wp::float32 var_632;
    wp::float32 var_633;
    wp::float32 var_634;
    const wp::int32 var_635 = 2;
    wp::float32 var_636;
    wp::float32 var_637;
    wp::float32 var_638;
    wp::vec_t<3, wp::float32> var_639;
    wp::vec_t<3, wp::float32> var_640;
    wp::vec_t<3, wp::float32> var_641;
    wp::vec_t<3, wp::float32> var_642;
    wp::float32 var_643;
    wp::vec_t<3, wp::float32> var_644;
    wp::vec_t<3, wp::float32> var_645;
    wp::vec_t<6, wp::float32> var_646;
    //---------
    // forward
    // def _fluid_force(                                                                      <L 458>
    // worldid, bodyid = wp.tid()                                                             <L 483>
    builtin_tid2d(var_0, var_1);
    // zero_force = wp.spatial_vector(wp.vec3(0.0), wp.vec3(0.0))                             <L 484>
    var_3 = wp::vec_t<3, wp::float32>(var_2);
    var_5 = wp::vec_t<3, wp::float32>(var_4);
    var_6 = wp::vec_t<6, wp::float32>(var_3, var_5);
    // if bodyid == 0:                                                                        <L 486>
    var_8 = (var_1 == var_7);
    if (var_8) {
        // fluid_applied_out[worldid, bodyid] = zero_force                                    <L 487>
        wp::array_store(var_fluid_applied_out, var_0, var_1, var_6);
        // return                                                                             <L 488>
        return;
    }
    // mass = body_mass[worldid % body_mass.shape[0], bodyid]                                 <L 491>
    var_9 = &(var_body_mass.shape);
    var_12 = wp::load(var_9);
    var_11 = wp::extract(var_12, var_10);
    var_13 = wp::mod(var_0, var_11);
    var_14 = wp::address(var_body_mass, var_13, var_1);
    var_17 = wp::load(var_14, var_body_mass, var_16);
    var_15 = wp::copy(var_17);
    // if mass < MJ_MINVAL:                                                                   <L 492>
    var_19 = (var_15 < var_18);
    if (var_19) {
        // fluid_applied_out[worldid, bodyid] = zero_force                                    <L 493>
        wp::array_store(var_fluid_applied_out, var_0, var_1, var_6);
        // return                                                                             <L 494>
        return;
    }
    // wind = opt_wind[worldid % opt_wind.shape[0]]                                           <L 496>
    var_20 = &(var_opt_wind.shape);
    var_23 = wp::load(var_20);
    var_22 = wp::extract(var_23, var_21);
    var_24 = wp::mod(var_0, var_22);
    var_25 = wp::address(var_opt_wind, var_24);
    var_28 = wp::load(var_25, var_opt_wind, var_27);
    var_26 = wp::copy(var_28);
    // density = opt_density[worldid % opt_density.shape[0]]                                  <L 497>
    var_29 = &(var_opt_density.shape);
    var_32 = wp::load(var_29);
    var_31 = wp::extract(var_32, var_30);
    var_33 = wp::mod(var_0, var_31);
    var_34 = wp::address(var_opt_density, var_33);
    var_37 = wp::load(var_34, var_opt_density, var_36);
    var_35 = wp::copy(var_37);
    // viscosity = opt_viscosity[worldid % opt_viscosity.shape[0]]                            <L 498>
    var_38 = &(var_opt_viscosity.shape);
    var_41 = wp::load(var_38);
    var_40 = wp::extract(var_41, var_39);
    var_42 = wp::mod(var_0, var_40);
    var_43 = wp::address(var_opt_viscosity, var_42);
    var_46 = wp::load(var_43, var_opt_viscosity, var_45);
    var_44 = wp::copy(var_46);
    // xipos = xipos_in[worldid, bodyid]                                                      <L 501>
    var_47 = wp::address(var_xipos_in, var_0, var_1);
    var_50 = wp::load(var_47, var_xipos_in, var_49);
    var_48 = wp::copy(var_50);
    // rot = ximat_in[worldid, bodyid]                                                        <L 502>
    var_51 = wp::address(var_ximat_in, var_0, var_1);
    var_54 = wp::load(var_51, var_ximat_in, var_53);
    var_52 = wp::copy(var_54);
    // rotT = wp.transpose(rot)                                                               <L 503>
    var_55 = wp::transpose(var_52);
    // cvel = cvel_in[worldid, bodyid]                                                        <L 504>
    var_56 = wp::address(var_cvel_in, var_0, var_1);
    var_59 = wp::load(var_56, var_cvel_in, var_58);
    var_57 = wp::copy(var_59);
    // ang_global = wp.spatial_top(cvel)                                                      <L 505>
    var_60 = wp::spatial_top(var_57);
    // lin_global = wp.spatial_bottom(cvel)                                                   <L 506>
    var_61 = wp::spatial_bottom(var_57);
    // subtree_root = subtree_com_in[worldid, body_rootid[bodyid]]                            <L 507>
    var_62 = wp::address(var_body_rootid, var_1);
    var_64 = wp::load(var_62, var_body_rootid, var_63);
    var_65 = wp::address(var_subtree_com_in, var_0, var_64);
    var_68 = wp::load(var_65, var_subtree_com_in, var_67);
    var_66 = wp::copy(var_68);
    // lin_com = lin_global - wp.cross(xipos - subtree_root, ang_global)                      <L 508>
    var_69 = wp::sub(var_48, var_66);
    var_70 = wp::cross(var_69, var_60);
    var_71 = wp::sub(var_61, var_70);
    // if body_fluid_ellipsoid[bodyid]:                                                       <L 510>
    var_72 = wp::address(var_body_fluid_ellipsoid, var_1);
    var_74 = wp::load(var_72, var_body_fluid_ellipsoid, var_73);
    if (var_74) {
        // force_global = wp.vec3(0.0)                                                        <L 511>
        var_76 = wp::vec_t<3, wp::float32>(var_75);
        // torque_global = wp.vec3(0.0)                                                       <L 512>
        var_78 = wp::vec_t<3, wp::float32>(var_77);
        // start = body_geomadr[bodyid]                                                       <L 514>
        var_79 = wp::address(var_body_geomadr, var_1);
        var_82 = wp::load(var_79, var_body_geomadr, var_81);
        var_80 = wp::copy(var_82);
        // count = body_geomnum[bodyid]                                                       <L 515>
        var_83 = wp::address(var_body_geomnum, var_1);
        var_86 = wp::load(var_83, var_body_geomnum, var_85);
        var_84 = wp::copy(var_86);
        // for i in range(count):                                                             <L 517>
        var_87 = wp::range(var_84);
        start_for_2:;
            if (iter_cmp(var_87) == 0) goto end_for_2;
            var_88 = wp::iter_next(var_87);
            // geomid = start + i                                                             <L 518>
            var_89 = wp::add(var_80, var_88);
            // coef = geom_fluid[geomid, 0]                                                   <L 519>
            var_91 = wp::address(var_geom_fluid, var_89, var_90);
            var_94 = wp::load(var_91, var_geom_fluid, var_93);
            var_92 = wp::copy(var_94);
            // if coef <= 0.0:                                                                <L 520>
            var_96 = (var_92 <= var_95);
            if (var_96) {
                // continue                                                                   <L 521>
                goto start_for_2;
            }
            // size = geom_size[worldid % geom_size.shape[0], geomid]                         <L 523>
            var_97 = &(var_geom_size.shape);
            var_100 = wp::load(var_97);
            var_99 = wp::extract(var_100, var_98);
            var_101 = wp::mod(var_0, var_99);
            var_102 = wp::address(var_geom_size, var_101, var_89);
            var_105 = wp::load(var_102, var_geom_size, var_104);
            var_103 = wp::copy(var_105);
            // semiaxes = geom_semiaxes(size, geom_type[geomid])                              <L 524>
            var_106 = wp::address(var_geom_type, var_89);
            var_109 = wp::load(var_106, var_geom_type, var_108);
            var_107 = geom_semiaxes_0(var_103, var_109);
            // geom_rot = geom_xmat_in[worldid, geomid]                                       <L 525>
            var_110 = wp::address(var_geom_xmat_in, var_0, var_89);
            var_113 = wp::load(var_110, var_geom_xmat_in, var_112);
            var_111 = wp::copy(var_113);
            // geom_rotT = wp.transpose(geom_rot)                                             <L 526>
            var_114 = wp::transpose(var_111);
            // geom_pos = geom_xpos_in[worldid, geomid]                                       <L 527>
            var_115 = wp::address(var_geom_xpos_in, var_0, var_89);
            var_118 = wp::load(var_115, var_geom_xpos_in, var_117);
            var_116 = wp::copy(var_118);
            // lin_point = lin_com + wp.cross(ang_global, geom_pos - xipos)                   <L 529>
            var_119 = wp::sub(var_116, var_48);
            var_120 = wp::cross(var_60, var_119);
            var_121 = wp::add(var_71, var_120);
            // l_ang = geom_rotT @ ang_global                                                 <L 531>
            var_122 = wp::mul(var_114, var_60);
            // l_lin = geom_rotT @ lin_point                                                  <L 532>
            var_123 = wp::mul(var_114, var_121);
            // if wind[0] or wind[1] or wind[2]:                                              <L 534>
            var_126 = wp::extract(var_26, var_125);
            var_124 = var_126;
            if (!var_124) {
                var_128 = wp::extract(var_26, var_127);
                var_124 = var_124 || var_128;
            }
            if (!var_124) {
                var_130 = wp::extract(var_26, var_129);
                var_124 = var_124 || var_130;
            }
            if (var_124) {
                // l_lin -= geom_rotT @ wind                                                  <L 535>
                var_131 = wp::mul(var_114, var_26);
                var_132 = wp::sub(var_123, var_131);
            }
            var_133 = wp::where(var_124, var_132, var_123);
            // lfrc_torque = wp.vec3(0.0)                                                     <L 537>
            var_135 = wp::vec_t<3, wp::float32>(var_134);
            // lfrc_force = wp.vec3(0.0)                                                      <L 538>
            var_137 = wp::vec_t<3, wp::float32>(var_136);
            // if density > 0.0:                                                              <L 540>
            var_139 = (var_35 > var_138);
            if (var_139) {
                // virtual_mass = wp.vec3(geom_fluid[geomid, 6], geom_fluid[geomid, 7], geom_fluid[geomid, 8])       <L 542>
                var_141 = wp::address(var_geom_fluid, var_89, var_140);
                var_143 = wp::address(var_geom_fluid, var_89, var_142);
                var_145 = wp::address(var_geom_fluid, var_89, var_144);
                var_148 = wp::load(var_141, var_geom_fluid, var_147);
                var_150 = wp::load(var_143, var_geom_fluid, var_149);
                var_152 = wp::load(var_145, var_geom_fluid, var_151);
                var_146 = wp::vec_t<3, wp::float32>(var_148, var_150, var_152);
                // virtual_inertia = wp.vec3(                                                 <L 543>
                // geom_fluid[geomid, 9],                                                     <L 544>
                var_154 = wp::address(var_geom_fluid, var_89, var_153);
                // geom_fluid[geomid, 10],                                                    <L 545>
                var_156 = wp::address(var_geom_fluid, var_89, var_155);
                // geom_fluid[geomid, 11],                                                    <L 546>
                var_158 = wp::address(var_geom_fluid, var_89, var_157);
                var_161 = wp::load(var_154, var_geom_fluid, var_160);
                var_163 = wp::load(var_156, var_geom_fluid, var_162);
                var_165 = wp::load(var_158, var_geom_fluid, var_164);
                var_159 = wp::vec_t<3, wp::float32>(var_161, var_163, var_165);
                // virtual_lin_mom = wp.vec3(                                                 <L 549>
                // density * virtual_mass[0] * l_lin[0],                                      <L 550>
                var_167 = wp::extract(var_146, var_166);
                var_168 = wp::mul(var_35, var_167);
                var_170 = wp::extract(var_133, var_169);
                var_171 = wp::mul(var_168, var_170);
                // density * virtual_mass[1] * l_lin[1],                                      <L 551>
                var_173 = wp::extract(var_146, var_172);
                var_174 = wp::mul(var_35, var_173);
                var_176 = wp::extract(var_133, var_175);
                var_177 = wp::mul(var_174, var_176);
                // density * virtual_mass[2] * l_lin[2],                                      <L 552>
                var_179 = wp::extract(var_146, var_178);
                var_180 = wp::mul(var_35, var_179);
                var_182 = wp::extract(var_133, var_181);
                var_183 = wp::mul(var_180, var_182);
                var_184 = wp::vec_t<3, wp::float32>(var_171, var_177, var_183);
                // virtual_ang_mom = wp.vec3(                                                 <L 554>
                // density * virtual_inertia[0] * l_ang[0],                                   <L 555>
                var_186 = wp::extract(var_159, var_185);
                var_187 = wp::mul(var_35, var_186);
                var_189 = wp::extract(var_122, var_188);
                var_190 = wp::mul(var_187, var_189);
                // density * virtual_inertia[1] * l_ang[1],                                   <L 556>
                var_192 = wp::extract(var_159, var_191);
                var_193 = wp::mul(var_35, var_192);
                var_195 = wp::extract(var_122, var_194);
                var_196 = wp::mul(var_193, var_195);
                // density * virtual_inertia[2] * l_ang[2],                                   <L 557>
                var_198 = wp::extract(var_159, var_197);
                var_199 = wp::mul(var_35, var_198);
                var_201 = wp::extract(var_122, var_200);
                var_202 = wp::mul(var_199, var_201);
                var_203 = wp::vec_t<3, wp::float32>(var_190, var_196, var_202);
                // added_mass_force = wp.cross(virtual_lin_mom, l_ang)                        <L 560>
                var_204 = wp::cross(var_184, var_122);
                // added_mass_torque = wp.cross(virtual_lin_mom, l_lin) + wp.cross(virtual_ang_mom, l_ang)       <L 561>
                var_205 = wp::cross(var_184, var_133);
                var_206 = wp::cross(var_203, var_122);
                var_207 = wp::add(var_205, var_206);
                // lfrc_force += added_mass_force                                             <L 563>
                var_208 = wp::add(var_137, var_204);
                // lfrc_torque += added_mass_torque                                           <L 564>
                var_209 = wp::add(var_135, var_207);
            }
            var_210 = wp::where(var_139, var_209, var_135);
            var_211 = wp::where(var_139, var_208, var_137);
            // magnus_coef = geom_fluid[geomid, 5]                                            <L 567>
            var_213 = wp::address(var_geom_fluid, var_89, var_212);
            var_216 = wp::load(var_213, var_geom_fluid, var_215);
            var_214 = wp::copy(var_216);
            // kutta_coef = geom_fluid[geomid, 4]                                             <L 568>
            var_218 = wp::address(var_geom_fluid, var_89, var_217);
            var_221 = wp::load(var_218, var_geom_fluid, var_220);
            var_219 = wp::copy(var_221);
            // blunt_drag_coef = geom_fluid[geomid, 1]                                        <L 569>
            var_223 = wp::address(var_geom_fluid, var_89, var_222);
            var_226 = wp::load(var_223, var_geom_fluid, var_225);
            var_224 = wp::copy(var_226);
            // slender_drag_coef = geom_fluid[geomid, 2]                                      <L 570>
            var_228 = wp::address(var_geom_fluid, var_89, var_227);
            var_231 = wp::load(var_228, var_geom_fluid, var_230);
            var_229 = wp::copy(var_231);
            // ang_drag_coef = geom_fluid[geomid, 3]                                          <L 571>
            var_233 = wp::address(var_geom_fluid, var_89, var_232);
            var_236 = wp::load(var_233, var_geom_fluid, var_235);
            var_234 = wp::copy(var_236);
            // volume = wp.static(4.0 / 3.0 * wp.pi) * semiaxes[0] * semiaxes[1] * semiaxes[2]       <L 573>
            var_239 = wp::extract(var_107, var_238);
            var_240 = wp::mul(var_237, var_239);
            var_242 = wp::extract(var_107, var_241);
            var_243 = wp::mul(var_240, var_242);
            var_245 = wp::extract(var_107, var_244);
            var_246 = wp::mul(var_243, var_245);
            // d_max = wp.max(wp.max(semiaxes[0], semiaxes[1]), semiaxes[2])                  <L 574>
            var_248 = wp::extract(var_107, var_247);
            var_250 = wp::extract(var_107, var_249);
            var_251 = wp::max(var_248, var_250);
            var_253 = wp::extract(var_107, var_252);
            var_254 = wp::max(var_251, var_253);
            // d_min = wp.min(wp.min(semiaxes[0], semiaxes[1]), semiaxes[2])                  <L 575>
            var_256 = wp::extract(var_107, var_255);
            var_258 = wp::extract(var_107, var_257);
            var_259 = wp::min(var_256, var_258);
            var_261 = wp::extract(var_107, var_260);
            var_262 = wp::min(var_259, var_261);
            // d_mid = semiaxes[0] + semiaxes[1] + semiaxes[2] - d_max - d_min                <L 576>
            var_264 = wp::extract(var_107, var_263);
            var_266 = wp::extract(var_107, var_265);
            var_267 = wp::add(var_264, var_266);
            var_269 = wp::extract(var_107, var_268);
            var_270 = wp::add(var_267, var_269);
            var_271 = wp::sub(var_270, var_254);
            var_272 = wp::sub(var_271, var_262);
            // A_max = wp.pi * d_max * d_mid                                                  <L 577>
            var_274 = wp::mul(var_273, var_254);
            var_275 = wp::mul(var_274, var_272);
            // lin_speed = wp.length(l_lin)                                                   <L 579>
            var_276 = wp::length(var_133);
            // inv_speed = wp.where(lin_speed > MJ_MINVAL, 1.0 / lin_speed, 0.0)              <L 580>
            var_277 = (var_276 > var_18);
            var_279 = wp::div(var_278, var_276);
            var_281 = wp::where(var_277, var_279, var_280);
            // v = l_lin * inv_speed                                                          <L 581>
            var_282 = wp::mul(var_133, var_281);
            // inv_dmax = wp.where(d_max > MJ_MINVAL, 1.0 / d_max, 0.0)                       <L 582>
            var_283 = (var_254 > var_18);
            var_285 = wp::div(var_284, var_254);
            var_287 = wp::where(var_283, var_285, var_286);
            // s = semiaxes * inv_dmax                                                        <L 583>
            var_288 = wp::mul(var_107, var_287);
            // magnus_force = wp.cross(l_ang, l_lin) * (magnus_coef * density * volume)       <L 585>
            var_289 = wp::cross(var_122, var_133);
            var_290 = wp::mul(var_214, var_35);
            var_291 = wp::mul(var_290, var_246);
            var_292 = wp::mul(var_289, var_291);
            // s12_sq = _pow2(s[1] * s[2])                                                    <L 587>
            var_294 = wp::extract(var_288, var_293);
            var_296 = wp::extract(var_288, var_295);
            var_297 = wp::mul(var_294, var_296);
            var_298 = _pow2_0(var_297);
            // s20_sq = _pow2(s[2] * s[0])                                                    <L 588>
            var_300 = wp::extract(var_288, var_299);
            var_302 = wp::extract(var_288, var_301);
            var_303 = wp::mul(var_300, var_302);
            var_304 = _pow2_0(var_303);
            // s01_sq = _pow2(s[0] * s[1])                                                    <L 589>
            var_306 = wp::extract(var_288, var_305);
            var_308 = wp::extract(var_288, var_307);
            var_309 = wp::mul(var_306, var_308);
            var_310 = _pow2_0(var_309);
            // proj_num = s12_sq * _pow2(v[0]) + s20_sq * _pow2(v[1]) + s01_sq * _pow2(v[2])       <L 591>
            var_312 = wp::extract(var_282, var_311);
            var_313 = _pow2_0(var_312);
            var_314 = wp::mul(var_298, var_313);
            var_316 = wp::extract(var_282, var_315);
            var_317 = _pow2_0(var_316);
            var_318 = wp::mul(var_304, var_317);
            var_319 = wp::add(var_314, var_318);
            var_321 = wp::extract(var_282, var_320);
            var_322 = _pow2_0(var_321);
            var_323 = wp::mul(var_310, var_322);
            var_324 = wp::add(var_319, var_323);
            // inv_proj_num = wp.where(proj_num > MJ_MINVAL, 1.0 / proj_num, 0.0)             <L 592>
            var_325 = (var_324 > var_18);
            var_327 = wp::div(var_326, var_324);
            var_329 = wp::where(var_325, var_327, var_328);
            // a = s12_sq * inv_proj_num                                                      <L 593>
            var_330 = wp::mul(var_298, var_329);
            // b = s20_sq * inv_proj_num                                                      <L 594>
            var_331 = wp::mul(var_304, var_329);
            // c = s01_sq * inv_proj_num                                                      <L 595>
            var_332 = wp::mul(var_310, var_329);
            // proj_denom = a * a * v[0] * v[0] + b * b * v[1] * v[1] + c * c * v[2] * v[2]       <L 596>
            var_333 = wp::mul(var_330, var_330);
            var_335 = wp::extract(var_282, var_334);
            var_336 = wp::mul(var_333, var_335);
            var_338 = wp::extract(var_282, var_337);
            var_339 = wp::mul(var_336, var_338);
            var_340 = wp::mul(var_331, var_331);
            var_342 = wp::extract(var_282, var_341);
            var_343 = wp::mul(var_340, var_342);
            var_345 = wp::extract(var_282, var_344);
            var_346 = wp::mul(var_343, var_345);
            var_347 = wp::add(var_339, var_346);
            var_348 = wp::mul(var_332, var_332);
            var_350 = wp::extract(var_282, var_349);
            var_351 = wp::mul(var_348, var_350);
            var_353 = wp::extract(var_282, var_352);
            var_354 = wp::mul(var_351, var_353);
            var_355 = wp::add(var_347, var_354);
            // A_proj = wp.pi * d_max * d_max * wp.sqrt(proj_num * proj_denom)                <L 598>
            var_357 = wp::mul(var_356, var_254);
            var_358 = wp::mul(var_357, var_254);
            var_359 = wp::mul(var_324, var_355);
            var_360 = wp::sqrt(var_359);
            var_361 = wp::mul(var_358, var_360);
            // cos_alpha = wp.where(proj_denom > MJ_MINVAL, 1.0 / proj_denom, 0.0)            <L 599>
            var_362 = (var_355 > var_18);
            var_364 = wp::div(var_363, var_355);
            var_366 = wp::where(var_362, var_364, var_365);
            // norm = wp.vec3(a * v[0], b * v[1], c * v[2])                                   <L 601>
            var_368 = wp::extract(var_282, var_367);
            var_369 = wp::mul(var_330, var_368);
            var_371 = wp::extract(var_282, var_370);
            var_372 = wp::mul(var_331, var_371);
            var_374 = wp::extract(var_282, var_373);
            var_375 = wp::mul(var_332, var_374);
            var_376 = wp::vec_t<3, wp::float32>(var_369, var_372, var_375);
            // kutta_force = wp.vec3(0.0)                                                     <L 603>
            var_378 = wp::vec_t<3, wp::float32>(var_377);
            // if density > 0.0 and kutta_coef != 0.0 and lin_speed > MJ_MINVAL:              <L 604>
            var_381 = (var_35 > var_380);
            var_379 = var_381;
            if (var_379) {
                var_383 = (var_219 != var_382);
                var_379 = var_379 && var_383;
            }
            if (var_379) {
                var_384 = (var_276 > var_18);
                var_379 = var_379 && var_384;
            }
            if (var_379) {
                // kutta_circ = wp.cross(norm, l_lin) * (kutta_coef * density * cos_alpha * A_proj)       <L 605>
                var_385 = wp::cross(var_376, var_133);
                var_386 = wp::mul(var_219, var_35);
                var_387 = wp::mul(var_386, var_366);
                var_388 = wp::mul(var_387, var_361);
                var_389 = wp::mul(var_385, var_388);
                // kutta_force = wp.cross(kutta_circ, l_lin)                                  <L 606>
                var_390 = wp::cross(var_389, var_133);
            }
            var_391 = wp::where(var_379, var_390, var_378);
            // eq_sphere_D = wp.static(2.0 / 3.0) * (semiaxes[0] + semiaxes[1] + semiaxes[2])       <L 608>
            var_394 = wp::extract(var_107, var_393);
            var_396 = wp::extract(var_107, var_395);
            var_397 = wp::add(var_394, var_396);
            var_399 = wp::extract(var_107, var_398);
            var_400 = wp::add(var_397, var_399);
            var_401 = wp::mul(var_392, var_400);
            // lin_visc_force_coef = wp.static(3.0 * wp.pi) * eq_sphere_D                     <L 609>
            var_403 = wp::mul(var_402, var_401);
            // lin_visc_torq_coef = wp.pi * eq_sphere_D * eq_sphere_D * eq_sphere_D           <L 610>
            var_405 = wp::mul(var_404, var_401);
            var_406 = wp::mul(var_405, var_401);
            var_407 = wp::mul(var_406, var_401);
            // I_max = wp.static(8.0 / 15.0 * wp.pi) * d_mid * _pow4(d_max)                   <L 612>
            var_409 = wp::mul(var_408, var_272);
            var_410 = _pow4_0(var_254);
            var_411 = wp::mul(var_409, var_410);
            // II0 = ellipsoid_max_moment(semiaxes, 0)                                        <L 613>
            var_413 = ellipsoid_max_moment_0(var_107, var_412);
            // II1 = ellipsoid_max_moment(semiaxes, 1)                                        <L 614>
            var_415 = ellipsoid_max_moment_0(var_107, var_414);
            // II2 = ellipsoid_max_moment(semiaxes, 2)                                        <L 615>
            var_417 = ellipsoid_max_moment_0(var_107, var_416);
            // mom_visc = wp.vec3(                                                            <L 617>
            // l_ang[0] * (ang_drag_coef * II0 + slender_drag_coef * (I_max - II0)),          <L 618>
            var_419 = wp::extract(var_122, var_418);
            var_420 = wp::mul(var_234, var_413);
            var_421 = wp::sub(var_411, var_413);
            var_422 = wp::mul(var_229, var_421);
            var_423 = wp::add(var_420, var_422);
            var_424 = wp::mul(var_419, var_423);
            // l_ang[1] * (ang_drag_coef * II1 + slender_drag_coef * (I_max - II1)),          <L 619>
            var_426 = wp::extract(var_122, var_425);
            var_427 = wp::mul(var_234, var_415);
            var_428 = wp::sub(var_411, var_415);
            var_429 = wp::mul(var_229, var_428);
            var_430 = wp::add(var_427, var_429);
            var_431 = wp::mul(var_426, var_430);
            // l_ang[2] * (ang_drag_coef * II2 + slender_drag_coef * (I_max - II2)),          <L 620>
            var_433 = wp::extract(var_122, var_432);
            var_434 = wp::mul(var_234, var_417);
            var_435 = wp::sub(var_411, var_417);
            var_436 = wp::mul(var_229, var_435);
            var_437 = wp::add(var_434, var_436);
            var_438 = wp::mul(var_433, var_437);
            var_439 = wp::vec_t<3, wp::float32>(var_424, var_431, var_438);
            // drag_lin_coef = viscosity * lin_visc_force_coef + density * lin_speed * (       <L 623>
            var_440 = wp::mul(var_44, var_403);
            var_441 = wp::mul(var_35, var_276);
            // A_proj * blunt_drag_coef + slender_drag_coef * (A_max - A_proj)                <L 624>
            var_442 = wp::mul(var_361, var_224);
            var_443 = wp::sub(var_275, var_361);
            var_444 = wp::mul(var_229, var_443);
            var_445 = wp::add(var_442, var_444);
            var_446 = wp::mul(var_441, var_445);
            var_447 = wp::add(var_440, var_446);
            // drag_ang_coef = viscosity * lin_visc_torq_coef + density * wp.length(mom_visc)       <L 626>
            var_448 = wp::mul(var_44, var_407);
            var_449 = wp::length(var_439);
            var_450 = wp::mul(var_35, var_449);
            var_451 = wp::add(var_448, var_450);
            // lfrc_torque -= drag_ang_coef * l_ang                                           <L 628>
            var_452 = wp::mul(var_451, var_122);
            var_453 = wp::sub(var_210, var_452);
            // lfrc_force += magnus_force + kutta_force - drag_lin_coef * l_lin               <L 629>
            var_454 = wp::add(var_292, var_391);
            var_455 = wp::mul(var_447, var_133);
            var_456 = wp::sub(var_454, var_455);
            var_457 = wp::add(var_211, var_456);
            // lfrc_torque *= coef                                                            <L 631>
            var_458 = wp::mul(var_453, var_92);
            // lfrc_force *= coef                                                             <L 632>
            var_459 = wp::mul(var_457, var_92);
            // geom_force = geom_rot @ lfrc_force                                             <L 635>
            var_460 = wp::mul(var_111, var_459);
            // force_global += geom_force                                                     <L 636>
            var_461 = wp::add(var_76, var_460);
            // torque_global += geom_rot @ lfrc_torque + wp.cross(geom_pos - xipos, geom_force)       <L 637>
            var_462 = wp::mul(var_111, var_458);
            var_463 = wp::sub(var_116, var_48);
            var_464 = wp::cross(var_463, var_460);
            var_465 = wp::add(var_462, var_464);
            var_466 = wp::add(var_78, var_465);
            wp::assign(var_76, var_461);
            wp::assign(var_78, var_466);
            goto start_for_2;
        end_for_2:;
        // fluid_applied_out[worldid, bodyid] = wp.spatial_vector(force_global, torque_global)       <L 639>
        var_467 = wp::vec_t<6, wp::float32>(var_76, var_78);
        wp::array_store(var_fluid_applied_out, var_0, var_1, var_467);
        // return                                                                             <L 640>
        return;
    }
    var_469 = wp::load(var_72, var_body_fluid_ellipsoid, var_468);
    // l_ang = rotT @ ang_global                                                              <L 642>
    var_470 = wp::mul(var_55, var_60);
    // l_lin = rotT @ lin_com                                                                 <L 643>
    var_471 = wp::mul(var_55, var_71);
    // if wind[0] or wind[1] or wind[2]:                                                      <L 645>
    var_474 = wp::extract(var_26, var_473);
    var_472 = var_474;
    if (!var_472) {
        var_476 = wp::extract(var_26, var_475);
        var_472 = var_472 || var_476;
    }
    if (!var_472) {
        var_478 = wp::extract(var_26, var_477);
        var_472 = var_472 || var_478;
    }
    if (var_472) {
        // l_lin -= rotT @ wind                                                               <L 646>
        var_479 = wp::mul(var_55, var_26);
        var_480 = wp::sub(var_471, var_479);
    }
    var_481 = wp::where(var_472, var_480, var_471);
    // lfrc_torque = wp.vec3(0.0)                                                             <L 648>
    var_483 = wp::vec_t<3, wp::float32>(var_482);
    // lfrc_force = wp.vec3(0.0)                                                              <L 649>
    var_485 = wp::vec_t<3, wp::float32>(var_484);
    // has_viscosity = viscosity > 0.0                                                        <L 651>
    var_487 = (var_44 > var_486);
    // has_density = density > 0.0                                                            <L 652>
    var_489 = (var_35 > var_488);
    // if has_viscosity or has_density:                                                       <L 654>
    var_490 = var_487;
    if (!var_490) {
        var_490 = var_490 || var_489;
    }
    if (var_490) {
        // inertia = body_inertia[worldid % body_inertia.shape[0], bodyid]                    <L 655>
        var_491 = &(var_body_inertia.shape);
        var_494 = wp::load(var_491);
        var_493 = wp::extract(var_494, var_492);
        var_495 = wp::mod(var_0, var_493);
        var_496 = wp::address(var_body_inertia, var_495, var_1);
        var_499 = wp::load(var_496, var_body_inertia, var_498);
        var_497 = wp::copy(var_499);
        // mass = body_mass[worldid % body_mass.shape[0], bodyid]                             <L 656>
        var_500 = &(var_body_mass.shape);
        var_503 = wp::load(var_500);
        var_502 = wp::extract(var_503, var_501);
        var_504 = wp::mod(var_0, var_502);
        var_505 = wp::address(var_body_mass, var_504, var_1);
        var_508 = wp::load(var_505, var_body_mass, var_507);
        var_506 = wp::copy(var_508);
        // scl = 6.0 / mass                                                                   <L 657>
        var_510 = wp::div(var_509, var_506);
        // box0 = wp.sqrt(wp.max(MJ_MINVAL, inertia[1] + inertia[2] - inertia[0]) * scl)       <L 658>
        var_512 = wp::extract(var_497, var_511);
        var_514 = wp::extract(var_497, var_513);
        var_515 = wp::add(var_512, var_514);
        var_517 = wp::extract(var_497, var_516);
        var_518 = wp::sub(var_515, var_517);
        var_519 = wp::max(var_18, var_518);
        var_520 = wp::mul(var_519, var_510);
        var_521 = wp::sqrt(var_520);
        // box1 = wp.sqrt(wp.max(MJ_MINVAL, inertia[0] + inertia[2] - inertia[1]) * scl)       <L 659>
        var_523 = wp::extract(var_497, var_522);
        var_525 = wp::extract(var_497, var_524);
        var_526 = wp::add(var_523, var_525);
        var_528 = wp::extract(var_497, var_527);
        var_529 = wp::sub(var_526, var_528);
        var_530 = wp::max(var_18, var_529);
        var_531 = wp::mul(var_530, var_510);
        var_532 = wp::sqrt(var_531);
        // box2 = wp.sqrt(wp.max(MJ_MINVAL, inertia[0] + inertia[1] - inertia[2]) * scl)       <L 660>
        var_534 = wp::extract(var_497, var_533);
        var_536 = wp::extract(var_497, var_535);
        var_537 = wp::add(var_534, var_536);
        var_539 = wp::extract(var_497, var_538);
        var_540 = wp::sub(var_537, var_539);
        var_541 = wp::max(var_18, var_540);
        var_542 = wp::mul(var_541, var_510);
        var_543 = wp::sqrt(var_542);
    }
    var_544 = wp::where(var_490, var_506, var_15);
    // if has_viscosity:                                                                      <L 662>
    var_545 = wp::copy(var_487);
    if (var_545) {
        // diam = (box0 + box1 + box2) / 3.0                                                  <L 663>
        var_546 = wp::add(var_521, var_532);
        var_547 = wp::add(var_546, var_543);
        var_549 = wp::div(var_547, var_548);
        // lfrc_torque = -l_ang * wp.pow(diam, 3.0) * wp.pi * viscosity                       <L 664>
        var_550 = wp::neg(var_470);
        var_552 = wp::pow(var_549, var_551);
        var_553 = wp::mul(var_550, var_552);
        var_555 = wp::mul(var_553, var_554);
        var_556 = wp::mul(var_555, var_44);
        // lfrc_force = -3.0 * l_lin * diam * wp.pi * viscosity                               <L 665>
        var_558 = wp::mul(var_557, var_481);
        var_559 = wp::mul(var_558, var_549);
        var_561 = wp::mul(var_559, var_560);
        var_562 = wp::mul(var_561, var_44);
    }
    var_563 = wp::where(var_545, var_556, var_483);
    var_564 = wp::where(var_545, var_562, var_485);
    // if has_density:                                                                        <L 667>
    var_565 = wp::copy(var_489);
    if (var_565) {
        // lfrc_force -= wp.vec3(                                                             <L 668>
        // 0.5 * density * box1 * box2 * wp.abs(l_lin[0]) * l_lin[0],                         <L 669>
        var_567 = wp::mul(var_566, var_35);
        var_568 = wp::mul(var_567, var_532);
        var_569 = wp::mul(var_568, var_543);
        var_571 = wp::extract(var_481, var_570);
        var_572 = wp::abs(var_571);
        var_573 = wp::mul(var_569, var_572);
        var_575 = wp::extract(var_481, var_574);
        var_576 = wp::mul(var_573, var_575);
        // 0.5 * density * box0 * box2 * wp.abs(l_lin[1]) * l_lin[1],                         <L 670>
        var_578 = wp::mul(var_577, var_35);
        var_579 = wp::mul(var_578, var_521);
        var_580 = wp::mul(var_579, var_543);
        var_582 = wp::extract(var_481, var_581);
        var_583 = wp::abs(var_582);
        var_584 = wp::mul(var_580, var_583);
        var_586 = wp::extract(var_481, var_585);
        var_587 = wp::mul(var_584, var_586);
        // 0.5 * density * box0 * box1 * wp.abs(l_lin[2]) * l_lin[2],                         <L 671>
        var_589 = wp::mul(var_588, var_35);
        var_590 = wp::mul(var_589, var_521);
        var_591 = wp::mul(var_590, var_532);
        var_593 = wp::extract(var_481, var_592);
        var_594 = wp::abs(var_593);
        var_595 = wp::mul(var_591, var_594);
        var_597 = wp::extract(var_481, var_596);
        var_598 = wp::mul(var_595, var_597);
        var_599 = wp::vec_t<3, wp::float32>(var_576, var_587, var_598);
        // lfrc_force -= wp.vec3(                                                             <L 668>
        var_600 = wp::sub(var_564, var_599);
        // scl = density / 64.0                                                               <L 674>
        var_602 = wp::div(var_35, var_601);
        // box0_pow4 = wp.pow(box0, 4.0)                                                      <L 675>
        var_604 = wp::pow(var_521, var_603);
        // box1_pow4 = wp.pow(box1, 4.0)                                                      <L 676>
        var_606 = wp::pow(var_532, var_605);
        // box2_pow4 = wp.pow(box2, 4.0)                                                      <L 677>
        var_608 = wp::pow(var_543, var_607);
        // lfrc_torque -= wp.vec3(                                                            <L 678>
        // box0 * (box1_pow4 + box2_pow4) * wp.abs(l_ang[0]) * l_ang[0] * scl,                <L 679>
        var_609 = wp::add(var_606, var_608);
        var_610 = wp::mul(var_521, var_609);
        var_612 = wp::extract(var_470, var_611);
        var_613 = wp::abs(var_612);
        var_614 = wp::mul(var_610, var_613);
        var_616 = wp::extract(var_470, var_615);
        var_617 = wp::mul(var_614, var_616);
        var_618 = wp::mul(var_617, var_602);
        // box1 * (box0_pow4 + box2_pow4) * wp.abs(l_ang[1]) * l_ang[1] * scl,                <L 680>
        var_619 = wp::add(var_604, var_608);
        var_620 = wp::mul(var_532, var_619);
        var_622 = wp::extract(var_470, var_621);
        var_623 = wp::abs(var_622);
        var_624 = wp::mul(var_620, var_623);
        var_626 = wp::extract(var_470, var_625);
        var_627 = wp::mul(var_624, var_626);
        var_628 = wp::mul(var_627, var_602);
        // box2 * (box0_pow4 + box1_pow4) * wp.abs(l_ang[2]) * l_ang[2] * scl,                <L 681>
        var_629 = wp::add(var_604, var_606);
        var_630 = wp::mul(var_543, var_629);
        var_632 = wp::extract(var_470, var_631);
        var_633 = wp::abs(var_632);
        var_634 = wp::mul(var_630, var_633);
        var_636 = wp::extract(var_470, var_635);
        var_637 = wp::mul(var_634, var_636);
        var_638 = wp::mul(var_637, var_602);
        var_639 = wp::vec_t<3, wp::float32>(var_618, var_628, var_638);
        // lfrc_torque -= wp.vec3(                                                            <L 678>
        var_640 = wp::sub(var_563, var_639);
    }
    var_641 = wp::where(var_565, var_640, var_563);
    var_642 = wp::where(var_565, var_600, var_564);
    var_643 = wp::where(var_565, var_602, var_510);
    // torque_global = rot @ lfrc_torque                                                      <L 684>
    var_644 = wp::mul(var_52, var_641);
    // force_global = rot @ lfrc_force                                                        <L 685>
    var_645 = wp::mul(var_52, var_642);
    // fluid_applied_out[worldid, bodyid] = wp.spatial_vector(force_global, torque_global)       <L 687>
    var_646 = wp::vec_t<6, wp::float32>(var_645, var_644);
    wp::array_store(var_fluid_applied_out, var_0, var_1, var_646);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _fluid_force_1b6cd78c_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__fluid_force_1b6cd78c *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _fluid_force_1b6cd78c_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _fluid_force_1b6cd78c_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _fluid_force_1b6cd78c_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__fluid_force_1b6cd78c *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _fluid_force_1b6cd78c_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _fluid_force_1b6cd78c_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__fluid_force_1b6cd78c *_wp_args)
{
    _fluid_force_1b6cd78c_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__eff_contact_build_83fda232 {
    wp::array_t<wp::float32> opt_timestep;
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> body_weldid;
    wp::array_t<wp::int32> body_dofnum;
    wp::array_t<wp::int32> body_dofadr;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::int32> dof_parentid;
    wp::array_t<wp::int32> geom_type;
    wp::array_t<wp::int32> flex_dim;
    wp::array_t<wp::int32> flex_vertadr;
    wp::array_t<wp::int32> flex_elemadr;
    wp::array_t<wp::int32> flex_elemnum;
    wp::array_t<wp::int32> flex_elemdataadr;
    wp::array_t<wp::int32> flex_plasticadr;
    wp::array_t<wp::int32> flex_vertbodyid;
    wp::array_t<wp::int32> flex_elem;
    wp::array_t<wp::int32> M_rownnz;
    wp::array_t<wp::int32> M_rowadr;
    wp::int32 efm_con_max_dof;
    wp::array_t<bool> flex_rod_has_twist;
    wp::array_t<wp::int32> flex_rod_edgeadr;
    wp::array_t<wp::int32> flex_rod_edgenum;
    wp::array_t<wp::int32> flex_rodedge_jnt;
    wp::array_t<wp::vec_t<2, wp::int32>> flex_elem_rodedge;
    wp::array_t<wp::int32> flex_vert_rodelem;
    wp::array_t<wp::float32> plastic_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flexvert_xpos_in;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::float32> contact_dist_in;
    wp::array_t<wp::vec_t<3, wp::float32>> contact_pos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> contact_frame_in;
    wp::array_t<wp::vec_t<2, wp::int32>> contact_geom_in;
    wp::array_t<wp::vec_t<2, wp::int32>> contact_flex_in;
    wp::array_t<wp::vec_t<2, wp::int32>> contact_elem_in;
    wp::array_t<wp::vec_t<2, wp::int32>> contact_vert_in;
    wp::array_t<wp::int32> contact_worldid_in;
    wp::array_t<wp::int32> contact_type_in;
    wp::array_t<wp::int32> nacon_in;
    wp::array_t<wp::int32> efm_con_dof_out;
    wp::array_t<wp::float32> efm_con_val_out;
    wp::array_t<wp::float32> efm_con_scale_out;
    wp::array_t<wp::float32> efm_con_force_out;
    wp::array_t<wp::int32> efm_con_nnz_out;
};


template <bool wp_linear_contiguous>
static void _eff_contact_build_83fda232_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__eff_contact_build_83fda232 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_opt_timestep = _wp_args->opt_timestep;
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_body_weldid = _wp_args->body_weldid;
    wp::array_t<wp::int32> var_body_dofnum = _wp_args->body_dofnum;
    wp::array_t<wp::int32> var_body_dofadr = _wp_args->body_dofadr;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::int32> var_dof_parentid = _wp_args->dof_parentid;
    wp::array_t<wp::int32> var_geom_type = _wp_args->geom_type;
    wp::array_t<wp::int32> var_flex_dim = _wp_args->flex_dim;
    wp::array_t<wp::int32> var_flex_vertadr = _wp_args->flex_vertadr;
    wp::array_t<wp::int32> var_flex_elemadr = _wp_args->flex_elemadr;
    wp::array_t<wp::int32> var_flex_elemnum = _wp_args->flex_elemnum;
    wp::array_t<wp::int32> var_flex_elemdataadr = _wp_args->flex_elemdataadr;
    wp::array_t<wp::int32> var_flex_plasticadr = _wp_args->flex_plasticadr;
    wp::array_t<wp::int32> var_flex_vertbodyid = _wp_args->flex_vertbodyid;
    wp::array_t<wp::int32> var_flex_elem = _wp_args->flex_elem;
    wp::array_t<wp::int32> var_M_rownnz = _wp_args->M_rownnz;
    wp::array_t<wp::int32> var_M_rowadr = _wp_args->M_rowadr;
    wp::int32 var_efm_con_max_dof = _wp_args->efm_con_max_dof;
    wp::array_t<bool> var_flex_rod_has_twist = _wp_args->flex_rod_has_twist;
    wp::array_t<wp::int32> var_flex_rod_edgeadr = _wp_args->flex_rod_edgeadr;
    wp::array_t<wp::int32> var_flex_rod_edgenum = _wp_args->flex_rod_edgenum;
    wp::array_t<wp::int32> var_flex_rodedge_jnt = _wp_args->flex_rodedge_jnt;
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_elem_rodedge = _wp_args->flex_elem_rodedge;
    wp::array_t<wp::int32> var_flex_vert_rodelem = _wp_args->flex_vert_rodelem;
    wp::array_t<wp::float32> var_plastic_in = _wp_args->plastic_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in = _wp_args->xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in = _wp_args->flexvert_xpos_in;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::float32> var_contact_dist_in = _wp_args->contact_dist_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_contact_pos_in = _wp_args->contact_pos_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_in = _wp_args->contact_frame_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_geom_in = _wp_args->contact_geom_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_flex_in = _wp_args->contact_flex_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_elem_in = _wp_args->contact_elem_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_contact_vert_in = _wp_args->contact_vert_in;
    wp::array_t<wp::int32> var_contact_worldid_in = _wp_args->contact_worldid_in;
    wp::array_t<wp::int32> var_contact_type_in = _wp_args->contact_type_in;
    wp::array_t<wp::int32> var_nacon_in = _wp_args->nacon_in;
    wp::array_t<wp::int32> var_efm_con_dof_out = _wp_args->efm_con_dof_out;
    wp::array_t<wp::float32> var_efm_con_val_out = _wp_args->efm_con_val_out;
    wp::array_t<wp::float32> var_efm_con_scale_out = _wp_args->efm_con_scale_out;
    wp::array_t<wp::float32> var_efm_con_force_out = _wp_args->efm_con_force_out;
    wp::array_t<wp::int32> var_efm_con_nnz_out = _wp_args->efm_con_nnz_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    const wp::int32 var_7 = 4;
    const wp::int32 var_8 = 4;
    wp::int32 var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    bool var_13;
    bool var_14;
    const wp::int32 var_15 = 0;
    const wp::float32 var_16 = 0.0;
    wp::float32 var_17;
    const wp::float32 var_18 = 0.0;
    wp::float32 var_19;
    wp::int32* var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    wp::shape_t* var_24;
    const wp::int32 var_25 = 0;
    wp::int32 var_26;
    wp::shape_t var_27;
    wp::int32 var_28;
    wp::float32* var_29;
    wp::float32 var_30;
    const wp::int32 var_31 = 1;
    wp::float32 var_32;
    wp::vec_t<2, wp::int32>* var_33;
    wp::vec_t<2, wp::int32> var_34;
    const wp::int32 var_35 = 1;
    wp::vec_t<2, wp::int32> var_36;
    wp::vec_t<2, wp::int32>* var_37;
    wp::vec_t<2, wp::int32> var_38;
    const wp::int32 var_39 = 1;
    wp::vec_t<2, wp::int32> var_40;
    wp::vec_t<2, wp::int32>* var_41;
    wp::vec_t<2, wp::int32> var_42;
    const wp::int32 var_43 = 1;
    wp::vec_t<2, wp::int32> var_44;
    wp::vec_t<2, wp::int32>* var_45;
    wp::vec_t<2, wp::int32> var_46;
    const wp::int32 var_47 = 1;
    wp::vec_t<2, wp::int32> var_48;
    const wp::int32 var_49 = 0;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    const wp::int32 var_53 = 0;
    wp::int32 var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    const wp::int32 var_57 = 0;
    wp::int32 var_58;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    const wp::float32 var_62 = 0.0;
    wp::float32 var_63;
    bool var_64;
    const wp::int32 var_65 = 0;
    const wp::float32 var_66 = 0.0;
    wp::float32 var_67;
    const wp::float32 var_68 = 0.0;
    wp::float32 var_69;
    wp::float32* var_70;
    wp::float32 var_71;
    const wp::int32 var_72 = 1;
    wp::float32 var_73;
    wp::vec_t<3, wp::float32>* var_74;
    wp::vec_t<3, wp::float32> var_75;
    const wp::int32 var_76 = 1;
    wp::vec_t<3, wp::float32> var_77;
    wp::mat_t<3, 3, wp::float32>* var_78;
    const wp::int32 var_79 = 0;
    wp::vec_t<3, wp::float32> var_80;
    const wp::int32 var_81 = 1;
    wp::mat_t<3, 3, wp::float32> var_82;
    const wp::int32 var_83 = 0;
    wp::int32 var_84;
    const wp::int32 var_85 = 0;
    const bool var_86 = true;
    wp::int32 var_87;
    const wp::int32 var_88 = 0;
    bool var_89;
    const bool var_90 = false;
    bool var_91;
    bool var_92;
    wp::int32 var_93;
    wp::int32 var_94;
    const wp::int32 var_95 = 1;
    bool var_96;
    const wp::float32 var_97 = 1.0;
    const wp::float32 var_98 = -1.0;
    wp::float32 var_99;
    const wp::int32 var_100 = 0;
    bool var_101;
    wp::int32* var_102;
    wp::int32 var_103;
    const wp::int32 var_104 = 1;
    wp::int32 var_105;
    wp::int32* var_106;
    const wp::int32 var_107 = 1;
    wp::int32 var_108;
    wp::int32* var_109;
    wp::int32 var_110;
    const wp::int32 var_111 = 1;
    wp::int32 var_112;
    wp::int32* var_113;
    const wp::int32 var_114 = 3;
    bool var_115;
    const wp::int32 var_116 = 1;
    wp::int32 var_117;
    wp::int32* var_118;
    wp::int32 var_119;
    const wp::int32 var_120 = 1;
    wp::int32 var_121;
    wp::mat_t<3, 3, wp::float32>* var_122;
    wp::mat_t<3, 3, wp::float32> var_123;
    const wp::int32 var_124 = 2;
    wp::mat_t<3, 3, wp::float32> var_125;
    wp::vec_t<3, wp::float32> var_126;
    const wp::int32 var_127 = 0;
    wp::int32 var_128;
    wp::float32 var_129;
    wp::float32 var_130;
    wp::int32 var_131;
    const wp::int32 var_132 = 1;
    wp::int32 var_133;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::int32 var_136;
    const wp::int32 var_137 = 2;
    wp::int32 var_138;
    wp::float32 var_139;
    wp::float32 var_140;
    wp::int32 var_141;
    wp::int32 var_142;
    const wp::int32 var_143 = 0;
    bool var_144;
    wp::int32* var_145;
    wp::int32 var_146;
    const wp::int32 var_147 = 1;
    wp::int32 var_148;
    const wp::int32 var_149 = 1;
    wp::int32 var_150;
    wp::int32* var_151;
    wp::int32 var_152;
    wp::int32 var_153;
    const wp::int32 var_154 = 1;
    wp::int32 var_155;
    wp::vec_t<4, wp::float32> var_156;
    wp::range_t var_157;
    wp::int32 var_158;
    wp::int32* var_159;
    wp::int32 var_160;
    wp::int32* var_161;
    wp::int32 var_162;
    const wp::int32 var_163 = 1;
    wp::int32 var_164;
    const wp::int32 var_165 = 1;
    wp::int32 var_166;
    wp::int32* var_167;
    const wp::int32 var_168 = 1;
    wp::int32 var_169;
    wp::int32* var_170;
    wp::int32 var_171;
    const wp::int32 var_172 = 1;
    wp::int32 var_173;
    wp::int32* var_174;
    const wp::int32 var_175 = 3;
    bool var_176;
    const wp::int32 var_177 = 1;
    wp::int32 var_178;
    wp::int32* var_179;
    wp::int32 var_180;
    const wp::int32 var_181 = 1;
    wp::int32 var_182;
    wp::mat_t<3, 3, wp::float32>* var_183;
    wp::mat_t<3, 3, wp::float32> var_184;
    const wp::int32 var_185 = 2;
    wp::mat_t<3, 3, wp::float32> var_186;
    wp::vec_t<3, wp::float32> var_187;
    const wp::int32 var_188 = 0;
    wp::int32 var_189;
    wp::float32 var_190;
    wp::float32 var_191;
    wp::float32 var_192;
    wp::float32 var_193;
    wp::int32 var_194;
    const wp::int32 var_195 = 1;
    wp::int32 var_196;
    wp::float32 var_197;
    wp::float32 var_198;
    wp::float32 var_199;
    wp::float32 var_200;
    wp::int32 var_201;
    const wp::int32 var_202 = 2;
    wp::int32 var_203;
    wp::float32 var_204;
    wp::float32 var_205;
    wp::float32 var_206;
    wp::float32 var_207;
    wp::int32 var_208;
    wp::int32 var_209;
    wp::int32 var_210;
    wp::int32 var_211;
    wp::int32 var_212;
    wp::int32 var_213;
    wp::vec_t<3, wp::float32> var_214;
    wp::int32 var_215;
    wp::int32 var_216;
    wp::vec_t<3, wp::float32> var_217;
    wp::vec_t<3, wp::float32> var_218;
    bool var_219;
    wp::int32 var_220;
    wp::int32 var_221;
    wp::vec_t<3, wp::float32> var_222;
    wp::vec_t<3, wp::float32> var_223;
    wp::float32 var_224;
    wp::float32 var_225;
    wp::float32 var_226;
    wp::vec_t<3, wp::float32> var_227;
    wp::vec_t<3, wp::float32> var_228;
    wp::vec_t<3, wp::float32> var_229;
    wp::vec_t<3, wp::float32> var_230;
    const wp::int32 var_231 = 0;
    bool var_232;
    wp::float32 var_233;
    wp::int32 var_234;
    wp::int32 var_235;
    bool var_236;
    const wp::int32 var_237 = 0;
    const wp::int32 var_238 = 1;
    bool var_239;
    wp::int32 var_240;
    const wp::int32 var_241 = 1;
    bool var_242;
    wp::vec_t<3, wp::float32> var_243;
    const wp::int32 var_244 = 1;
    bool var_245;
    wp::float32 var_246;
    const wp::int32 var_247 = 1;
    bool var_248;
    const wp::float32 var_249 = 1.0;
    const wp::float32 var_250 = -1.0;
    wp::float32 var_251;
    wp::int32* var_252;
    const wp::int32 var_253 = 1;
    wp::int32 var_254;
    wp::vec_t<3, wp::float32>* var_255;
    wp::vec_t<3, wp::float32> var_256;
    const wp::int32 var_257 = 2;
    wp::vec_t<3, wp::float32> var_258;
    wp::vec_t<3, wp::float32> var_259;
    wp::int32* var_260;
    wp::int32 var_261;
    const wp::int32 var_262 = 1;
    wp::int32 var_263;
    wp::int32* var_264;
    wp::int32* var_265;
    wp::int32 var_266;
    const wp::int32 var_267 = 1;
    wp::int32 var_268;
    const wp::int32 var_269 = 1;
    wp::int32 var_270;
    const wp::int32 var_271 = 1;
    wp::int32 var_272;
    const wp::int32 var_273 = 0;
    bool var_274;
    wp::vec_t<6, wp::float32>* var_275;
    wp::float32 var_276;
    wp::float32 var_277;
    wp::vec_t<3, wp::float32> var_278;
    wp::vec_t<3, wp::float32> var_279;
    const wp::int32 var_280 = 2;
    wp::vec_t<6, wp::float32> var_281;
    wp::float32 var_282;
    wp::int32 var_283;
    wp::int32* var_284;
    wp::int32 var_285;
    const wp::int32 var_286 = 1;
    wp::int32 var_287;
    const wp::int32 var_288 = 1;
    const wp::int32 var_289 = 1;
    bool var_290;
    wp::int32 var_291;
    const wp::int32 var_292 = 1;
    bool var_293;
    wp::vec_t<3, wp::float32> var_294;
    const wp::int32 var_295 = 1;
    bool var_296;
    wp::float32 var_297;
    const wp::int32 var_298 = 1;
    bool var_299;
    const wp::float32 var_300 = 1.0;
    const wp::float32 var_301 = -1.0;
    wp::float32 var_302;
    wp::int32* var_303;
    const wp::int32 var_304 = 1;
    wp::int32 var_305;
    wp::vec_t<3, wp::float32>* var_306;
    wp::vec_t<3, wp::float32> var_307;
    const wp::int32 var_308 = 2;
    wp::vec_t<3, wp::float32> var_309;
    wp::vec_t<3, wp::float32> var_310;
    wp::int32* var_311;
    wp::int32 var_312;
    const wp::int32 var_313 = 1;
    wp::int32 var_314;
    wp::int32* var_315;
    wp::int32* var_316;
    wp::int32 var_317;
    const wp::int32 var_318 = 1;
    wp::int32 var_319;
    const wp::int32 var_320 = 1;
    wp::int32 var_321;
    const wp::int32 var_322 = 1;
    wp::int32 var_323;
    const wp::int32 var_324 = 0;
    bool var_325;
    wp::vec_t<6, wp::float32>* var_326;
    wp::float32 var_327;
    wp::float32 var_328;
    wp::vec_t<3, wp::float32> var_329;
    wp::vec_t<3, wp::float32> var_330;
    const wp::int32 var_331 = 2;
    wp::vec_t<6, wp::float32> var_332;
    wp::float32 var_333;
    wp::int32 var_334;
    wp::int32* var_335;
    wp::int32 var_336;
    const wp::int32 var_337 = 1;
    wp::int32 var_338;
    wp::int32 var_339;
    const wp::int32 var_340 = 1;
    const bool var_341 = true;
    wp::int32 var_342;
    const wp::int32 var_343 = 0;
    bool var_344;
    const bool var_345 = false;
    bool var_346;
    bool var_347;
    wp::int32 var_348;
    wp::int32 var_349;
    const wp::int32 var_350 = 1;
    bool var_351;
    const wp::float32 var_352 = 1.0;
    const wp::float32 var_353 = -1.0;
    wp::float32 var_354;
    const wp::int32 var_355 = 0;
    bool var_356;
    wp::int32* var_357;
    wp::int32 var_358;
    const wp::int32 var_359 = 1;
    wp::int32 var_360;
    wp::int32* var_361;
    const wp::int32 var_362 = 1;
    wp::int32 var_363;
    wp::int32* var_364;
    wp::int32 var_365;
    const wp::int32 var_366 = 1;
    wp::int32 var_367;
    wp::int32* var_368;
    const wp::int32 var_369 = 3;
    bool var_370;
    const wp::int32 var_371 = 1;
    wp::int32 var_372;
    wp::int32* var_373;
    wp::int32 var_374;
    const wp::int32 var_375 = 1;
    wp::int32 var_376;
    wp::mat_t<3, 3, wp::float32>* var_377;
    wp::mat_t<3, 3, wp::float32> var_378;
    const wp::int32 var_379 = 2;
    wp::mat_t<3, 3, wp::float32> var_380;
    wp::vec_t<3, wp::float32> var_381;
    const wp::int32 var_382 = 0;
    wp::int32 var_383;
    wp::float32 var_384;
    wp::float32 var_385;
    wp::int32 var_386;
    const wp::int32 var_387 = 1;
    wp::int32 var_388;
    wp::float32 var_389;
    wp::float32 var_390;
    wp::int32 var_391;
    const wp::int32 var_392 = 2;
    wp::int32 var_393;
    wp::float32 var_394;
    wp::float32 var_395;
    wp::int32 var_396;
    wp::int32 var_397;
    wp::int32 var_398;
    wp::vec_t<3, wp::float32> var_399;
    wp::int32 var_400;
    const wp::int32 var_401 = 0;
    bool var_402;
    wp::int32* var_403;
    wp::int32 var_404;
    const wp::int32 var_405 = 1;
    wp::int32 var_406;
    const wp::int32 var_407 = 1;
    wp::int32 var_408;
    wp::int32* var_409;
    wp::int32 var_410;
    wp::int32 var_411;
    const wp::int32 var_412 = 1;
    wp::int32 var_413;
    wp::vec_t<4, wp::float32> var_414;
    wp::range_t var_415;
    wp::int32 var_416;
    wp::int32* var_417;
    wp::int32 var_418;
    wp::int32* var_419;
    wp::int32 var_420;
    const wp::int32 var_421 = 1;
    wp::int32 var_422;
    const wp::int32 var_423 = 1;
    wp::int32 var_424;
    wp::int32* var_425;
    const wp::int32 var_426 = 1;
    wp::int32 var_427;
    wp::int32* var_428;
    wp::int32 var_429;
    const wp::int32 var_430 = 1;
    wp::int32 var_431;
    wp::int32* var_432;
    const wp::int32 var_433 = 3;
    bool var_434;
    const wp::int32 var_435 = 1;
    wp::int32 var_436;
    wp::int32* var_437;
    wp::int32 var_438;
    const wp::int32 var_439 = 1;
    wp::int32 var_440;
    wp::mat_t<3, 3, wp::float32>* var_441;
    wp::mat_t<3, 3, wp::float32> var_442;
    const wp::int32 var_443 = 2;
    wp::mat_t<3, 3, wp::float32> var_444;
    wp::vec_t<3, wp::float32> var_445;
    const wp::int32 var_446 = 0;
    wp::int32 var_447;
    wp::float32 var_448;
    wp::float32 var_449;
    wp::float32 var_450;
    wp::float32 var_451;
    wp::int32 var_452;
    const wp::int32 var_453 = 1;
    wp::int32 var_454;
    wp::float32 var_455;
    wp::float32 var_456;
    wp::float32 var_457;
    wp::float32 var_458;
    wp::int32 var_459;
    const wp::int32 var_460 = 2;
    wp::int32 var_461;
    wp::float32 var_462;
    wp::float32 var_463;
    wp::float32 var_464;
    wp::float32 var_465;
    wp::int32 var_466;
    wp::int32 var_467;
    wp::int32 var_468;
    wp::vec_t<3, wp::float32> var_469;
    wp::int32 var_470;
    wp::int32 var_471;
    wp::int32 var_472;
    wp::int32 var_473;
    wp::vec_t<4, wp::float32> var_474;
    wp::int32 var_475;
    wp::int32 var_476;
    wp::int32 var_477;
    wp::int32 var_478;
    wp::int32 var_479;
    wp::vec_t<3, wp::float32> var_480;
    wp::int32 var_481;
    wp::int32 var_482;
    wp::int32 var_483;
    wp::int32 var_484;
    wp::vec_t<4, wp::float32> var_485;
    wp::int32 var_486;
    wp::int32 var_487;
    wp::vec_t<3, wp::float32> var_488;
    wp::vec_t<3, wp::float32> var_489;
    bool var_490;
    wp::int32 var_491;
    wp::int32 var_492;
    wp::vec_t<3, wp::float32> var_493;
    wp::vec_t<3, wp::float32> var_494;
    wp::float32 var_495;
    wp::float32 var_496;
    wp::float32 var_497;
    wp::vec_t<3, wp::float32> var_498;
    wp::vec_t<3, wp::float32> var_499;
    wp::vec_t<3, wp::float32> var_500;
    wp::vec_t<3, wp::float32> var_501;
    const wp::int32 var_502 = 0;
    bool var_503;
    wp::float32 var_504;
    wp::int32 var_505;
    wp::int32 var_506;
    bool var_507;
    const wp::int32 var_508 = 0;
    const wp::int32 var_509 = 1;
    bool var_510;
    wp::int32 var_511;
    const wp::int32 var_512 = 1;
    bool var_513;
    wp::vec_t<3, wp::float32> var_514;
    const wp::int32 var_515 = 1;
    bool var_516;
    wp::float32 var_517;
    const wp::int32 var_518 = 1;
    bool var_519;
    const wp::float32 var_520 = 1.0;
    const wp::float32 var_521 = -1.0;
    wp::float32 var_522;
    wp::int32* var_523;
    const wp::int32 var_524 = 1;
    wp::int32 var_525;
    wp::vec_t<3, wp::float32>* var_526;
    wp::vec_t<3, wp::float32> var_527;
    const wp::int32 var_528 = 2;
    wp::vec_t<3, wp::float32> var_529;
    wp::vec_t<3, wp::float32> var_530;
    wp::int32* var_531;
    wp::int32 var_532;
    const wp::int32 var_533 = 1;
    wp::int32 var_534;
    wp::int32* var_535;
    wp::int32* var_536;
    wp::int32 var_537;
    const wp::int32 var_538 = 1;
    wp::int32 var_539;
    const wp::int32 var_540 = 1;
    wp::int32 var_541;
    const wp::int32 var_542 = 1;
    wp::int32 var_543;
    const wp::int32 var_544 = 0;
    bool var_545;
    wp::vec_t<6, wp::float32>* var_546;
    wp::float32 var_547;
    wp::float32 var_548;
    wp::vec_t<3, wp::float32> var_549;
    wp::vec_t<3, wp::float32> var_550;
    const wp::int32 var_551 = 2;
    wp::vec_t<6, wp::float32> var_552;
    wp::float32 var_553;
    wp::int32 var_554;
    wp::int32* var_555;
    wp::int32 var_556;
    const wp::int32 var_557 = 1;
    wp::int32 var_558;
    const wp::int32 var_559 = 1;
    const wp::int32 var_560 = 1;
    bool var_561;
    wp::int32 var_562;
    const wp::int32 var_563 = 1;
    bool var_564;
    wp::vec_t<3, wp::float32> var_565;
    const wp::int32 var_566 = 1;
    bool var_567;
    wp::float32 var_568;
    const wp::int32 var_569 = 1;
    bool var_570;
    const wp::float32 var_571 = 1.0;
    const wp::float32 var_572 = -1.0;
    wp::float32 var_573;
    wp::int32* var_574;
    const wp::int32 var_575 = 1;
    wp::int32 var_576;
    wp::vec_t<3, wp::float32>* var_577;
    wp::vec_t<3, wp::float32> var_578;
    const wp::int32 var_579 = 2;
    wp::vec_t<3, wp::float32> var_580;
    wp::vec_t<3, wp::float32> var_581;
    wp::int32* var_582;
    wp::int32 var_583;
    const wp::int32 var_584 = 1;
    wp::int32 var_585;
    wp::int32* var_586;
    wp::int32* var_587;
    wp::int32 var_588;
    const wp::int32 var_589 = 1;
    wp::int32 var_590;
    const wp::int32 var_591 = 1;
    wp::int32 var_592;
    const wp::int32 var_593 = 1;
    wp::int32 var_594;
    const wp::int32 var_595 = 0;
    bool var_596;
    wp::vec_t<6, wp::float32>* var_597;
    wp::float32 var_598;
    wp::float32 var_599;
    wp::vec_t<3, wp::float32> var_600;
    wp::vec_t<3, wp::float32> var_601;
    const wp::int32 var_602 = 2;
    wp::vec_t<6, wp::float32> var_603;
    wp::float32 var_604;
    wp::int32 var_605;
    wp::int32* var_606;
    wp::int32 var_607;
    const wp::int32 var_608 = 1;
    wp::int32 var_609;
    wp::int32 var_610;
    wp::int32 var_611;
    wp::vec_t<3, wp::float32> var_612;
    wp::float32 var_613;
    wp::float32 var_614;
    wp::vec_t<3, wp::float32> var_615;
    wp::vec_t<3, wp::float32> var_616;
    wp::int32 var_617;
    wp::int32 var_618;
    wp::int32 var_619;
    wp::int32 var_620;
    wp::int32 var_621;
    wp::float32 var_622;
    wp::int32 var_623;
    wp::int32 var_624;
    wp::int32 var_625;
    wp::vec_t<3, wp::float32> var_626;
    wp::int32 var_627;
    wp::int32 var_628;
    wp::int32 var_629;
    wp::int32 var_630;
    wp::vec_t<4, wp::float32> var_631;
    wp::int32 var_632;
    wp::int32 var_633;
    wp::vec_t<3, wp::float32> var_634;
    wp::vec_t<3, wp::float32> var_635;
    bool var_636;
    wp::int32 var_637;
    wp::int32 var_638;
    wp::vec_t<3, wp::float32> var_639;
    wp::vec_t<3, wp::float32> var_640;
    wp::float32 var_641;
    wp::float32 var_642;
    wp::float32 var_643;
    wp::vec_t<3, wp::float32> var_644;
    wp::vec_t<3, wp::float32> var_645;
    wp::vec_t<3, wp::float32> var_646;
    wp::vec_t<3, wp::float32> var_647;
    wp::int32 var_648;
    wp::int32 var_649;
    wp::vec_t<3, wp::float32> var_650;
    wp::float32 var_651;
    wp::float32 var_652;
    wp::vec_t<3, wp::float32> var_653;
    wp::vec_t<3, wp::float32> var_654;
    wp::int32 var_655;
    wp::int32 var_656;
    const wp::int32 var_657 = 0;
    wp::int32 var_658;
    wp::range_t var_659;
    wp::int32 var_660;
    wp::float32* var_661;
    wp::float32 var_662;
    const wp::int32 var_663 = 2;
    wp::float32 var_664;
    const wp::float32 var_665 = 1e-12;
    bool var_666;
    bool var_667;
    wp::int32* var_668;
    wp::int32 var_669;
    const wp::int32 var_670 = 2;
    wp::int32 var_671;
    wp::float32* var_672;
    wp::float32 var_673;
    const wp::int32 var_674 = 2;
    wp::float32 var_675;
    const wp::int32 var_676 = 1;
    wp::int32 var_677;
    wp::int32 var_678;
    const wp::int32 var_679 = 0;
    bool var_680;
    wp::float32 var_681;
    const wp::float32 var_682 = 0.0;
    wp::float32 var_683;
    wp::float32 var_684;
    wp::float32 var_685;
    wp::float32 var_686;
    wp::float32 var_687;
    const wp::float32 var_688 = 0.0;
    wp::float32 var_689;
    const wp::float32 var_690 = 0.0;
    wp::float32 var_691;
    //---------
    // forward
    // def _eff_contact_build(                                                                <L 4776>
    // cid = wp.tid()                                                                         <L 4828>
    var_0 = builtin_tid1d();
    // if cid >= nacon_in[0]:                                                                 <L 4829>
    var_2 = wp::address(var_nacon_in, var_1);
    var_5 = wp::load(var_2, var_nacon_in, var_4);
    var_3 = (var_0 >= var_5);
    if (var_3) {
        // return                                                                             <L 4830>
        return;
    }
    // if not bool(contact_type_in[cid] & int(ContactType.PASSIVE)):                          <L 4832>
    var_6 = wp::address(var_contact_type_in, var_0);
    var_9 = wp::int(var_8);
    var_12 = wp::load(var_6, var_contact_type_in, var_11);
    var_10 = wp::bit_and(var_12, var_9);
    var_13 = bool(var_10);
    var_14 = wp::unot(var_13);
    if (var_14) {
        // efm_con_nnz_out[cid] = 0                                                           <L 4833>
        wp::array_store(var_efm_con_nnz_out, var_0, var_15);
        // efm_con_force_out[cid] = float(0.0)                                                <L 4834>
        var_17 = wp::float(var_16);
        wp::array_store(var_efm_con_force_out, var_0, var_17);
        // efm_con_scale_out[cid] = float(0.0)                                                <L 4835>
        var_19 = wp::float(var_18);
        wp::array_store(var_efm_con_scale_out, var_0, var_19);
        // return                                                                             <L 4836>
        return;
    }
    // worldid = contact_worldid_in[cid]                                                      <L 4838>
    var_20 = wp::address(var_contact_worldid_in, var_0);
    var_23 = wp::load(var_20, var_contact_worldid_in, var_22);
    var_21 = wp::copy(var_23);
    // timestep = opt_timestep[worldid % opt_timestep.shape[0]]                               <L 4839>
    var_24 = &(var_opt_timestep.shape);
    var_27 = wp::load(var_24);
    var_26 = wp::extract(var_27, var_25);
    var_28 = wp::mod(var_21, var_26);
    var_29 = wp::address(var_opt_timestep, var_28);
    var_32 = wp::load(var_29, var_opt_timestep, var_31);
    var_30 = wp::copy(var_32);
    // geom_pair = contact_geom_in[cid]                                                       <L 4840>
    var_33 = wp::address(var_contact_geom_in, var_0);
    var_36 = wp::load(var_33, var_contact_geom_in, var_35);
    var_34 = wp::copy(var_36);
    // flex_pair = contact_flex_in[cid]                                                       <L 4841>
    var_37 = wp::address(var_contact_flex_in, var_0);
    var_40 = wp::load(var_37, var_contact_flex_in, var_39);
    var_38 = wp::copy(var_40);
    // elem_pair = contact_elem_in[cid]                                                       <L 4842>
    var_41 = wp::address(var_contact_elem_in, var_0);
    var_44 = wp::load(var_41, var_contact_elem_in, var_43);
    var_42 = wp::copy(var_44);
    // vert_pair = contact_vert_in[cid]                                                       <L 4843>
    var_45 = wp::address(var_contact_vert_in, var_0);
    var_48 = wp::load(var_45, var_contact_vert_in, var_47);
    var_46 = wp::copy(var_48);
    // flex0 = flex_pair[0]                                                                   <L 4844>
    var_50 = wp::extract(var_38, var_49);
    // flex1 = flex_pair[1]                                                                   <L 4845>
    var_52 = wp::extract(var_38, var_51);
    // elem0 = elem_pair[0]                                                                   <L 4846>
    var_54 = wp::extract(var_42, var_53);
    // elem1 = elem_pair[1]                                                                   <L 4847>
    var_56 = wp::extract(var_42, var_55);
    // vert0 = vert_pair[0]                                                                   <L 4848>
    var_58 = wp::extract(var_46, var_57);
    // vert1 = vert_pair[1]                                                                   <L 4849>
    var_60 = wp::extract(var_46, var_59);
    // k = _flex_contact_stiffness(                                                           <L 4851>
    // body_weldid,                                                                           <L 4852>
    // body_dofnum,                                                                           <L 4853>
    // body_dofadr,                                                                           <L 4854>
    // flex_dim,                                                                              <L 4855>
    // flex_vertadr,                                                                          <L 4856>
    // flex_elemdataadr,                                                                      <L 4857>
    // flex_vertbodyid,                                                                       <L 4858>
    // flex_elem,                                                                             <L 4859>
    // M_rownnz,                                                                              <L 4860>
    // M_rowadr,                                                                              <L 4861>
    // M_in,                                                                                  <L 4862>
    // worldid,                                                                               <L 4863>
    // flex0,                                                                                 <L 4864>
    // flex1,                                                                                 <L 4865>
    // elem0,                                                                                 <L 4866>
    // elem1,                                                                                 <L 4867>
    // vert0,                                                                                 <L 4868>
    // vert1,                                                                                 <L 4869>
    var_61 = _flex_contact_stiffness_0(var_body_weldid, var_body_dofnum, var_body_dofadr, var_flex_dim, var_flex_vertadr, var_flex_elemdataadr, var_flex_vertbodyid, var_flex_elem, var_M_rownnz, var_M_rowadr, var_M_in, var_21, var_50, var_52, var_54, var_56, var_58, var_60);
    // if k <= float(0.0):                                                                    <L 4872>
    var_63 = wp::float(var_62);
    var_64 = (var_61 <= var_63);
    if (var_64) {
        // efm_con_nnz_out[cid] = 0                                                           <L 4873>
        wp::array_store(var_efm_con_nnz_out, var_0, var_65);
        // efm_con_force_out[cid] = float(0.0)                                                <L 4874>
        var_67 = wp::float(var_66);
        wp::array_store(var_efm_con_force_out, var_0, var_67);
        // efm_con_scale_out[cid] = float(0.0)                                                <L 4875>
        var_69 = wp::float(var_68);
        wp::array_store(var_efm_con_scale_out, var_0, var_69);
        // return                                                                             <L 4876>
        return;
    }
    // gap = contact_dist_in[cid]                                                             <L 4878>
    var_70 = wp::address(var_contact_dist_in, var_0);
    var_73 = wp::load(var_70, var_contact_dist_in, var_72);
    var_71 = wp::copy(var_73);
    // pos = contact_pos_in[cid]                                                              <L 4879>
    var_74 = wp::address(var_contact_pos_in, var_0);
    var_77 = wp::load(var_74, var_contact_pos_in, var_76);
    var_75 = wp::copy(var_77);
    // normal = contact_frame_in[cid][0]                                                      <L 4880>
    var_78 = wp::address(var_contact_frame_in, var_0);
    var_82 = wp::load(var_78, var_contact_frame_in, var_81);
    var_80 = wp::extract(var_82, var_79);
    // nnz = int(0)                                                                           <L 4882>
    var_84 = wp::int(var_83);
    // for side in range(2):                                                                  <L 4884>
    // fs = flex_pair[side]                                                                   <L 4885>
    var_87 = wp::extract(var_38, var_85);
    // if fs < 0:                                                                             <L 4886>
    var_89 = (var_87 < var_88);
    if (var_89) {
        // continue                                                                           <L 4887>
    }
    var_91 = wp::where(var_89, var_90, var_86);
    // vs = vert_pair[side]                                                                   <L 4888>
    var_92 = wp::copy(var_91);
    if (var_92) {
        var_93 = wp::extract(var_46, var_85);
        // es = elem_pair[side]                                                               <L 4889>
        var_94 = wp::extract(var_42, var_85);
        // sgn = 1.0 if side == 1 else -1.0                                                   <L 4890>
        var_96 = (var_85 == var_95);
        if (var_96) {
        }
        else {
        }
        var_99 = wp::where(var_96, var_97, var_98);
        // if vs >= 0:                                                                        <L 4891>
        var_101 = (var_93 >= var_100);
        if (var_101) {
            // gv = flex_vertadr[fs] + vs                                                     <L 4892>
            var_102 = wp::address(var_flex_vertadr, var_87);
            var_105 = wp::load(var_102, var_flex_vertadr, var_104);
            var_103 = wp::add(var_105, var_93);
            // b = body_weldid[flex_vertbodyid[gv]]                                           <L 4893>
            var_106 = wp::address(var_flex_vertbodyid, var_103);
            var_108 = wp::load(var_106, var_flex_vertbodyid, var_107);
            var_109 = wp::address(var_body_weldid, var_108);
            var_112 = wp::load(var_109, var_body_weldid, var_111);
            var_110 = wp::copy(var_112);
            // if body_dofnum[b] == 3:                                                        <L 4894>
            var_113 = wp::address(var_body_dofnum, var_110);
            var_117 = wp::load(var_113, var_body_dofnum, var_116);
            var_115 = (var_117 == var_114);
            if (var_115) {
                // da = body_dofadr[b]                                                        <L 4895>
                var_118 = wp::address(var_body_dofadr, var_110);
                var_121 = wp::load(var_118, var_body_dofadr, var_120);
                var_119 = wp::copy(var_121);
                // n_loc = wp.transpose(xmat_in[worldid, b]) @ normal                         <L 4896>
                var_122 = wp::address(var_xmat_in, var_21, var_110);
                var_125 = wp::load(var_122, var_xmat_in, var_124);
                var_123 = wp::transpose(var_125);
                var_126 = wp::mul(var_123, var_80);
                // for ax in range(3):                                                        <L 4897>
                // nnz = _add_con_dof(                                                        <L 4898>
                // efm_con_max_dof,                                                           <L 4899>
                // cid,                                                                       <L 4900>
                // da + ax,                                                                   <L 4901>
                var_128 = wp::add(var_119, var_127);
                // sgn * n_loc[ax],                                                           <L 4902>
                var_129 = wp::extract(var_126, var_127);
                var_130 = wp::mul(var_99, var_129);
                // nnz,                                                                       <L 4903>
                // efm_con_dof_out,                                                           <L 4904>
                // efm_con_val_out,                                                           <L 4905>
                var_131 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_128, var_130, var_84, var_efm_con_dof_out, var_efm_con_val_out);
                // nnz = _add_con_dof(                                                        <L 4898>
                // efm_con_max_dof,                                                           <L 4899>
                // cid,                                                                       <L 4900>
                // da + ax,                                                                   <L 4901>
                var_133 = wp::add(var_119, var_132);
                // sgn * n_loc[ax],                                                           <L 4902>
                var_134 = wp::extract(var_126, var_132);
                var_135 = wp::mul(var_99, var_134);
                // nnz,                                                                       <L 4903>
                // efm_con_dof_out,                                                           <L 4904>
                // efm_con_val_out,                                                           <L 4905>
                var_136 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_133, var_135, var_131, var_efm_con_dof_out, var_efm_con_val_out);
                // nnz = _add_con_dof(                                                        <L 4898>
                // efm_con_max_dof,                                                           <L 4899>
                // cid,                                                                       <L 4900>
                // da + ax,                                                                   <L 4901>
                var_138 = wp::add(var_119, var_137);
                // sgn * n_loc[ax],                                                           <L 4902>
                var_139 = wp::extract(var_126, var_137);
                var_140 = wp::mul(var_99, var_139);
                // nnz,                                                                       <L 4903>
                // efm_con_dof_out,                                                           <L 4904>
                // efm_con_val_out,                                                           <L 4905>
                var_141 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_138, var_140, var_136, var_efm_con_dof_out, var_efm_con_val_out);
            }
            var_142 = wp::where(var_115, var_141, var_84);
        }
        else {
            // elif es >= 0:                                                                  <L 4907>
            var_144 = (var_94 >= var_143);
            if (var_144) {
                // dims = flex_dim[fs]                                                        <L 4908>
                var_145 = wp::address(var_flex_dim, var_87);
                var_148 = wp::load(var_145, var_flex_dim, var_147);
                var_146 = wp::copy(var_148);
                // nvrts = dims + 1                                                           <L 4909>
                var_150 = wp::add(var_146, var_149);
                // bases = flex_elemdataadr[fs] + nvrts * es                                  <L 4910>
                var_151 = wp::address(var_flex_elemdataadr, var_87);
                var_152 = wp::mul(var_150, var_94);
                var_155 = wp::load(var_151, var_flex_elemdataadr, var_154);
                var_153 = wp::add(var_155, var_152);
                // ws = support.flex_elem_weights(                                            <L 4911>
                // flex_dim,                                                                  <L 4912>
                // flex_vertadr,                                                              <L 4913>
                // flex_elemdataadr,                                                          <L 4914>
                // flex_elem,                                                                 <L 4915>
                // flexvert_xpos_in,                                                          <L 4916>
                // fs,                                                                        <L 4917>
                // es,                                                                        <L 4918>
                // pos,                                                                       <L 4919>
                // worldid,                                                                   <L 4920>
                var_156 = flex_elem_weights_0(var_flex_dim, var_flex_vertadr, var_flex_elemdataadr, var_flex_elem, var_flexvert_xpos_in, var_87, var_94, var_75, var_21);
                // for j in range(nvrts):                                                     <L 4922>
                var_157 = wp::range(var_150);
                start_for_4:;
                    if (iter_cmp(var_157) == 0) goto end_for_4;
                    var_158 = wp::iter_next(var_157);
                    // gv = flex_vertadr[fs] + flex_elem[bases + j]                           <L 4923>
                    var_159 = wp::address(var_flex_vertadr, var_87);
                    var_160 = wp::add(var_153, var_158);
                    var_161 = wp::address(var_flex_elem, var_160);
                    var_164 = wp::load(var_159, var_flex_vertadr, var_163);
                    var_166 = wp::load(var_161, var_flex_elem, var_165);
                    var_162 = wp::add(var_164, var_166);
                    // b = body_weldid[flex_vertbodyid[gv]]                                   <L 4924>
                    var_167 = wp::address(var_flex_vertbodyid, var_162);
                    var_169 = wp::load(var_167, var_flex_vertbodyid, var_168);
                    var_170 = wp::address(var_body_weldid, var_169);
                    var_173 = wp::load(var_170, var_body_weldid, var_172);
                    var_171 = wp::copy(var_173);
                    // if body_dofnum[b] == 3:                                                <L 4925>
                    var_174 = wp::address(var_body_dofnum, var_171);
                    var_178 = wp::load(var_174, var_body_dofnum, var_177);
                    var_176 = (var_178 == var_175);
                    if (var_176) {
                        // da = body_dofadr[b]                                                <L 4926>
                        var_179 = wp::address(var_body_dofadr, var_171);
                        var_182 = wp::load(var_179, var_body_dofadr, var_181);
                        var_180 = wp::copy(var_182);
                        // n_loc = wp.transpose(xmat_in[worldid, b]) @ normal                 <L 4927>
                        var_183 = wp::address(var_xmat_in, var_21, var_171);
                        var_186 = wp::load(var_183, var_xmat_in, var_185);
                        var_184 = wp::transpose(var_186);
                        var_187 = wp::mul(var_184, var_80);
                        // for ax in range(3):                                                <L 4928>
                        // nnz = _add_con_dof(                                                <L 4929>
                        // efm_con_max_dof,                                                   <L 4930>
                        // cid,                                                               <L 4931>
                        // da + ax,                                                           <L 4932>
                        var_189 = wp::add(var_180, var_188);
                        // sgn * ws[j] * n_loc[ax],                                           <L 4933>
                        var_190 = wp::extract(var_156, var_158);
                        var_191 = wp::mul(var_99, var_190);
                        var_192 = wp::extract(var_187, var_188);
                        var_193 = wp::mul(var_191, var_192);
                        // nnz,                                                               <L 4934>
                        // efm_con_dof_out,                                                   <L 4935>
                        // efm_con_val_out,                                                   <L 4936>
                        var_194 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_189, var_193, var_84, var_efm_con_dof_out, var_efm_con_val_out);
                        // nnz = _add_con_dof(                                                <L 4929>
                        // efm_con_max_dof,                                                   <L 4930>
                        // cid,                                                               <L 4931>
                        // da + ax,                                                           <L 4932>
                        var_196 = wp::add(var_180, var_195);
                        // sgn * ws[j] * n_loc[ax],                                           <L 4933>
                        var_197 = wp::extract(var_156, var_158);
                        var_198 = wp::mul(var_99, var_197);
                        var_199 = wp::extract(var_187, var_195);
                        var_200 = wp::mul(var_198, var_199);
                        // nnz,                                                               <L 4934>
                        // efm_con_dof_out,                                                   <L 4935>
                        // efm_con_val_out,                                                   <L 4936>
                        var_201 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_196, var_200, var_194, var_efm_con_dof_out, var_efm_con_val_out);
                        // nnz = _add_con_dof(                                                <L 4929>
                        // efm_con_max_dof,                                                   <L 4930>
                        // cid,                                                               <L 4931>
                        // da + ax,                                                           <L 4932>
                        var_203 = wp::add(var_180, var_202);
                        // sgn * ws[j] * n_loc[ax],                                           <L 4933>
                        var_204 = wp::extract(var_156, var_158);
                        var_205 = wp::mul(var_99, var_204);
                        var_206 = wp::extract(var_187, var_202);
                        var_207 = wp::mul(var_205, var_206);
                        // nnz,                                                               <L 4934>
                        // efm_con_dof_out,                                                   <L 4935>
                        // efm_con_val_out,                                                   <L 4936>
                        var_208 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_203, var_207, var_201, var_efm_con_dof_out, var_efm_con_val_out);
                    }
                    var_209 = wp::where(var_176, var_208, var_84);
                    wp::assign(var_84, var_209);
                    goto start_for_4;
                end_for_4:;
            }
        }
        var_210 = wp::where(var_101, var_142, var_84);
        var_211 = wp::where(var_101, var_103, var_162);
        var_212 = wp::where(var_101, var_110, var_171);
        var_213 = wp::where(var_101, var_119, var_180);
        var_214 = wp::where(var_101, var_126, var_187);
        var_215 = wp::where(var_101, var_137, var_202);
        // (                                                                                  <L 4939>
        // ) = support.rod_contact_side_params(                                               <L 4955>
        // jnt_dofadr,                                                                        <L 4956>
        // geom_type,                                                                         <L 4957>
        // flex_vertadr,                                                                      <L 4958>
        // flex_elemadr,                                                                      <L 4959>
        // flex_elemnum,                                                                      <L 4960>
        // flex_elemdataadr,                                                                  <L 4961>
        // flex_plasticadr,                                                                   <L 4962>
        // flex_vertbodyid,                                                                   <L 4963>
        // flex_elem,                                                                         <L 4964>
        // flex_rod_has_twist,                                                                <L 4965>
        // flex_rod_edgeadr,                                                                  <L 4966>
        // flex_rod_edgenum,                                                                  <L 4967>
        // flex_rodedge_jnt,                                                                  <L 4968>
        // flex_elem_rodedge,                                                                 <L 4969>
        // flex_vert_rodelem,                                                                 <L 4970>
        // plastic_in,                                                                        <L 4971>
        // flexvert_xpos_in,                                                                  <L 4972>
        // worldid,                                                                           <L 4973>
        // side,                                                                              <L 4974>
        // geom_pair,                                                                         <L 4975>
        // flex_pair,                                                                         <L 4976>
        // elem_pair,                                                                         <L 4977>
        // vert_pair,                                                                         <L 4978>
        // gap,                                                                               <L 4979>
        // pos,                                                                               <L 4980>
        // normal,                                                                            <L 4981>
        rod_contact_side_params_0(var_jnt_dofadr, var_geom_type, var_flex_vertadr, var_flex_elemadr, var_flex_elemnum, var_flex_elemdataadr, var_flex_plasticadr, var_flex_vertbodyid, var_flex_elem, var_flex_rod_has_twist, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_jnt, var_flex_elem_rodedge, var_flex_vert_rodelem, var_plastic_in, var_flexvert_xpos_in, var_21, var_85, var_34, var_38, var_42, var_46, var_71, var_75, var_80, var_216, var_217, var_218, var_219, var_220, var_221, var_222, var_223, var_224, var_225, var_226, var_227, var_228, var_229, var_230);
        // if dof_twist >= 0:                                                                 <L 4983>
        var_232 = (var_216 >= var_231);
        if (var_232) {
            // nnz = _add_con_dof(                                                            <L 4984>
            // efm_con_max_dof,                                                               <L 4985>
            // cid,                                                                           <L 4986>
            // dof_twist,                                                                     <L 4987>
            // wp.dot(normal, dp_twist),                                                      <L 4988>
            var_233 = wp::dot(var_80, var_217);
            // nnz,                                                                           <L 4989>
            // efm_con_dof_out,                                                               <L 4990>
            // efm_con_val_out,                                                               <L 4991>
            var_234 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_216, var_233, var_210, var_efm_con_dof_out, var_efm_con_val_out);
        }
        var_235 = wp::where(var_232, var_234, var_210);
        // if active_rod:                                                                     <L 4993>
        var_236 = wp::copy(var_219);
        if (var_236) {
            // for ep in range(2):                                                            <L 4994>
            // bk = b1_rod if ep == 1 else b0_rod                                             <L 4995>
            var_239 = (var_237 == var_238);
            if (var_239) {
            }
            else {
            }
            var_240 = wp::where(var_239, var_221, var_220);
            // xk = x1_rod if ep == 1 else x0_rod                                             <L 4996>
            var_242 = (var_237 == var_241);
            if (var_242) {
            }
            else {
            }
            var_243 = wp::where(var_242, var_223, var_222);
            // wk = w1_rod if ep == 1 else w0_rod                                             <L 4997>
            var_245 = (var_237 == var_244);
            if (var_245) {
            }
            else {
            }
            var_246 = wp::where(var_245, var_225, var_224);
            // esgn = 1.0 if ep == 1 else -1.0                                                <L 4998>
            var_248 = (var_237 == var_247);
            if (var_248) {
            }
            else {
            }
            var_251 = wp::where(var_248, var_249, var_250);
            // xk_off = xk - subtree_com_in[worldid, body_rootid[bk]]                         <L 4999>
            var_252 = wp::address(var_body_rootid, var_240);
            var_254 = wp::load(var_252, var_body_rootid, var_253);
            var_255 = wp::address(var_subtree_com_in, var_21, var_254);
            var_258 = wp::load(var_255, var_subtree_com_in, var_257);
            var_256 = wp::sub(var_243, var_258);
            // con_minus_xk = pos - xk                                                        <L 5000>
            var_259 = wp::sub(var_75, var_243);
            // bw = body_weldid[bk]                                                           <L 5001>
            var_260 = wp::address(var_body_weldid, var_240);
            var_263 = wp::load(var_260, var_body_weldid, var_262);
            var_261 = wp::copy(var_263);
            // da_k = body_dofadr[bw] + body_dofnum[bw] - 1                                   <L 5002>
            var_264 = wp::address(var_body_dofadr, var_261);
            var_265 = wp::address(var_body_dofnum, var_261);
            var_268 = wp::load(var_264, var_body_dofadr, var_267);
            var_270 = wp::load(var_265, var_body_dofnum, var_269);
            var_266 = wp::add(var_268, var_270);
            var_272 = wp::sub(var_266, var_271);
            // while da_k >= 0:                                                               <L 5003>
            start_while_6:;
            var_274 = (var_272 >= var_273);
            if ((var_274) == false) goto end_while_6;
                // dp_k, _dr_k = support.rod_contact_dof_delta(                               <L 5004>
                // cdof_in[worldid, da_k],                                                    <L 5005>
                var_275 = wp::address(var_cdof_in, var_21, var_272);
                // xk_off,                                                                    <L 5006>
                // con_minus_xk,                                                              <L 5007>
                // t_rod,                                                                     <L 5008>
                // dvec_rod,                                                                  <L 5009>
                // t_cross_r_rod,                                                             <L 5010>
                // g_psi_rod,                                                                 <L 5011>
                // sgn * wk,                                                                  <L 5012>
                var_276 = wp::mul(var_99, var_246);
                // sgn * esgn,                                                                <L 5013>
                var_277 = wp::mul(var_99, var_251);
                // inv_le_rod,                                                                <L 5014>
                var_281 = wp::load(var_275, var_cdof_in, var_280);
                rod_contact_dof_delta_0(var_281, var_256, var_259, var_227, var_228, var_229, var_230, var_276, var_277, var_226, var_278, var_279);
                // nnz = _add_con_dof(                                                        <L 5016>
                // efm_con_max_dof,                                                           <L 5017>
                // cid,                                                                       <L 5018>
                // da_k,                                                                      <L 5019>
                // wp.dot(normal, dp_k),                                                      <L 5020>
                var_282 = wp::dot(var_80, var_278);
                // nnz,                                                                       <L 5021>
                // efm_con_dof_out,                                                           <L 5022>
                // efm_con_val_out,                                                           <L 5023>
                var_283 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_272, var_282, var_235, var_efm_con_dof_out, var_efm_con_val_out);
                // da_k = dof_parentid[da_k]                                                  <L 5025>
                var_284 = wp::address(var_dof_parentid, var_272);
                var_287 = wp::load(var_284, var_dof_parentid, var_286);
                var_285 = wp::copy(var_287);
                wp::assign(var_235, var_283);
                wp::assign(var_272, var_285);
    goto start_while_6;
    end_while_6:;
            // bk = b1_rod if ep == 1 else b0_rod                                             <L 4995>
            var_290 = (var_288 == var_289);
            if (var_290) {
            }
            else {
            }
            var_291 = wp::where(var_290, var_221, var_220);
            // xk = x1_rod if ep == 1 else x0_rod                                             <L 4996>
            var_293 = (var_288 == var_292);
            if (var_293) {
            }
            else {
            }
            var_294 = wp::where(var_293, var_223, var_222);
            // wk = w1_rod if ep == 1 else w0_rod                                             <L 4997>
            var_296 = (var_288 == var_295);
            if (var_296) {
            }
            else {
            }
            var_297 = wp::where(var_296, var_225, var_224);
            // esgn = 1.0 if ep == 1 else -1.0                                                <L 4998>
            var_299 = (var_288 == var_298);
            if (var_299) {
            }
            else {
            }
            var_302 = wp::where(var_299, var_300, var_301);
            // xk_off = xk - subtree_com_in[worldid, body_rootid[bk]]                         <L 4999>
            var_303 = wp::address(var_body_rootid, var_291);
            var_305 = wp::load(var_303, var_body_rootid, var_304);
            var_306 = wp::address(var_subtree_com_in, var_21, var_305);
            var_309 = wp::load(var_306, var_subtree_com_in, var_308);
            var_307 = wp::sub(var_294, var_309);
            // con_minus_xk = pos - xk                                                        <L 5000>
            var_310 = wp::sub(var_75, var_294);
            // bw = body_weldid[bk]                                                           <L 5001>
            var_311 = wp::address(var_body_weldid, var_291);
            var_314 = wp::load(var_311, var_body_weldid, var_313);
            var_312 = wp::copy(var_314);
            // da_k = body_dofadr[bw] + body_dofnum[bw] - 1                                   <L 5002>
            var_315 = wp::address(var_body_dofadr, var_312);
            var_316 = wp::address(var_body_dofnum, var_312);
            var_319 = wp::load(var_315, var_body_dofadr, var_318);
            var_321 = wp::load(var_316, var_body_dofnum, var_320);
            var_317 = wp::add(var_319, var_321);
            var_323 = wp::sub(var_317, var_322);
            // while da_k >= 0:                                                               <L 5003>
            start_while_8:;
            var_325 = (var_323 >= var_324);
            if ((var_325) == false) goto end_while_8;
                // dp_k, _dr_k = support.rod_contact_dof_delta(                               <L 5004>
                // cdof_in[worldid, da_k],                                                    <L 5005>
                var_326 = wp::address(var_cdof_in, var_21, var_323);
                // xk_off,                                                                    <L 5006>
                // con_minus_xk,                                                              <L 5007>
                // t_rod,                                                                     <L 5008>
                // dvec_rod,                                                                  <L 5009>
                // t_cross_r_rod,                                                             <L 5010>
                // g_psi_rod,                                                                 <L 5011>
                // sgn * wk,                                                                  <L 5012>
                var_327 = wp::mul(var_99, var_297);
                // sgn * esgn,                                                                <L 5013>
                var_328 = wp::mul(var_99, var_302);
                // inv_le_rod,                                                                <L 5014>
                var_332 = wp::load(var_326, var_cdof_in, var_331);
                rod_contact_dof_delta_0(var_332, var_307, var_310, var_227, var_228, var_229, var_230, var_327, var_328, var_226, var_329, var_330);
                // nnz = _add_con_dof(                                                        <L 5016>
                // efm_con_max_dof,                                                           <L 5017>
                // cid,                                                                       <L 5018>
                // da_k,                                                                      <L 5019>
                // wp.dot(normal, dp_k),                                                      <L 5020>
                var_333 = wp::dot(var_80, var_329);
                // nnz,                                                                       <L 5021>
                // efm_con_dof_out,                                                           <L 5022>
                // efm_con_val_out,                                                           <L 5023>
                var_334 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_323, var_333, var_235, var_efm_con_dof_out, var_efm_con_val_out);
                // da_k = dof_parentid[da_k]                                                  <L 5025>
                var_335 = wp::address(var_dof_parentid, var_323);
                var_338 = wp::load(var_335, var_dof_parentid, var_337);
                var_336 = wp::copy(var_338);
                wp::assign(var_235, var_334);
                wp::assign(var_323, var_336);
                wp::assign(var_278, var_329);
                wp::assign(var_279, var_330);
    goto start_while_8;
    end_while_8:;
        }
    }
    var_339 = wp::where(var_92, var_235, var_84);
    // fs = flex_pair[side]                                                                   <L 4885>
    var_342 = wp::extract(var_38, var_340);
    // if fs < 0:                                                                             <L 4886>
    var_344 = (var_342 < var_343);
    if (var_344) {
        // continue                                                                           <L 4887>
    }
    var_346 = wp::where(var_344, var_345, var_341);
    // vs = vert_pair[side]                                                                   <L 4888>
    var_347 = wp::copy(var_346);
    if (var_347) {
        var_348 = wp::extract(var_46, var_340);
        // es = elem_pair[side]                                                               <L 4889>
        var_349 = wp::extract(var_42, var_340);
        // sgn = 1.0 if side == 1 else -1.0                                                   <L 4890>
        var_351 = (var_340 == var_350);
        if (var_351) {
        }
        else {
        }
        var_354 = wp::where(var_351, var_352, var_353);
        // if vs >= 0:                                                                        <L 4891>
        var_356 = (var_348 >= var_355);
        if (var_356) {
            // gv = flex_vertadr[fs] + vs                                                     <L 4892>
            var_357 = wp::address(var_flex_vertadr, var_342);
            var_360 = wp::load(var_357, var_flex_vertadr, var_359);
            var_358 = wp::add(var_360, var_348);
            // b = body_weldid[flex_vertbodyid[gv]]                                           <L 4893>
            var_361 = wp::address(var_flex_vertbodyid, var_358);
            var_363 = wp::load(var_361, var_flex_vertbodyid, var_362);
            var_364 = wp::address(var_body_weldid, var_363);
            var_367 = wp::load(var_364, var_body_weldid, var_366);
            var_365 = wp::copy(var_367);
            // if body_dofnum[b] == 3:                                                        <L 4894>
            var_368 = wp::address(var_body_dofnum, var_365);
            var_372 = wp::load(var_368, var_body_dofnum, var_371);
            var_370 = (var_372 == var_369);
            if (var_370) {
                // da = body_dofadr[b]                                                        <L 4895>
                var_373 = wp::address(var_body_dofadr, var_365);
                var_376 = wp::load(var_373, var_body_dofadr, var_375);
                var_374 = wp::copy(var_376);
                // n_loc = wp.transpose(xmat_in[worldid, b]) @ normal                         <L 4896>
                var_377 = wp::address(var_xmat_in, var_21, var_365);
                var_380 = wp::load(var_377, var_xmat_in, var_379);
                var_378 = wp::transpose(var_380);
                var_381 = wp::mul(var_378, var_80);
                // for ax in range(3):                                                        <L 4897>
                // nnz = _add_con_dof(                                                        <L 4898>
                // efm_con_max_dof,                                                           <L 4899>
                // cid,                                                                       <L 4900>
                // da + ax,                                                                   <L 4901>
                var_383 = wp::add(var_374, var_382);
                // sgn * n_loc[ax],                                                           <L 4902>
                var_384 = wp::extract(var_381, var_382);
                var_385 = wp::mul(var_354, var_384);
                // nnz,                                                                       <L 4903>
                // efm_con_dof_out,                                                           <L 4904>
                // efm_con_val_out,                                                           <L 4905>
                var_386 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_383, var_385, var_339, var_efm_con_dof_out, var_efm_con_val_out);
                // nnz = _add_con_dof(                                                        <L 4898>
                // efm_con_max_dof,                                                           <L 4899>
                // cid,                                                                       <L 4900>
                // da + ax,                                                                   <L 4901>
                var_388 = wp::add(var_374, var_387);
                // sgn * n_loc[ax],                                                           <L 4902>
                var_389 = wp::extract(var_381, var_387);
                var_390 = wp::mul(var_354, var_389);
                // nnz,                                                                       <L 4903>
                // efm_con_dof_out,                                                           <L 4904>
                // efm_con_val_out,                                                           <L 4905>
                var_391 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_388, var_390, var_386, var_efm_con_dof_out, var_efm_con_val_out);
                // nnz = _add_con_dof(                                                        <L 4898>
                // efm_con_max_dof,                                                           <L 4899>
                // cid,                                                                       <L 4900>
                // da + ax,                                                                   <L 4901>
                var_393 = wp::add(var_374, var_392);
                // sgn * n_loc[ax],                                                           <L 4902>
                var_394 = wp::extract(var_381, var_392);
                var_395 = wp::mul(var_354, var_394);
                // nnz,                                                                       <L 4903>
                // efm_con_dof_out,                                                           <L 4904>
                // efm_con_val_out,                                                           <L 4905>
                var_396 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_393, var_395, var_391, var_efm_con_dof_out, var_efm_con_val_out);
            }
            var_397 = wp::where(var_370, var_396, var_339);
            var_398 = wp::where(var_370, var_374, var_213);
            var_399 = wp::where(var_370, var_381, var_214);
            var_400 = wp::where(var_370, var_392, var_215);
        }
        else {
            // elif es >= 0:                                                                  <L 4907>
            var_402 = (var_349 >= var_401);
            if (var_402) {
                // dims = flex_dim[fs]                                                        <L 4908>
                var_403 = wp::address(var_flex_dim, var_342);
                var_406 = wp::load(var_403, var_flex_dim, var_405);
                var_404 = wp::copy(var_406);
                // nvrts = dims + 1                                                           <L 4909>
                var_408 = wp::add(var_404, var_407);
                // bases = flex_elemdataadr[fs] + nvrts * es                                  <L 4910>
                var_409 = wp::address(var_flex_elemdataadr, var_342);
                var_410 = wp::mul(var_408, var_349);
                var_413 = wp::load(var_409, var_flex_elemdataadr, var_412);
                var_411 = wp::add(var_413, var_410);
                // ws = support.flex_elem_weights(                                            <L 4911>
                // flex_dim,                                                                  <L 4912>
                // flex_vertadr,                                                              <L 4913>
                // flex_elemdataadr,                                                          <L 4914>
                // flex_elem,                                                                 <L 4915>
                // flexvert_xpos_in,                                                          <L 4916>
                // fs,                                                                        <L 4917>
                // es,                                                                        <L 4918>
                // pos,                                                                       <L 4919>
                // worldid,                                                                   <L 4920>
                var_414 = flex_elem_weights_0(var_flex_dim, var_flex_vertadr, var_flex_elemdataadr, var_flex_elem, var_flexvert_xpos_in, var_342, var_349, var_75, var_21);
                // for j in range(nvrts):                                                     <L 4922>
                var_415 = wp::range(var_408);
                start_for_10:;
                    if (iter_cmp(var_415) == 0) goto end_for_10;
                    var_416 = wp::iter_next(var_415);
                    // gv = flex_vertadr[fs] + flex_elem[bases + j]                           <L 4923>
                    var_417 = wp::address(var_flex_vertadr, var_342);
                    var_418 = wp::add(var_411, var_416);
                    var_419 = wp::address(var_flex_elem, var_418);
                    var_422 = wp::load(var_417, var_flex_vertadr, var_421);
                    var_424 = wp::load(var_419, var_flex_elem, var_423);
                    var_420 = wp::add(var_422, var_424);
                    // b = body_weldid[flex_vertbodyid[gv]]                                   <L 4924>
                    var_425 = wp::address(var_flex_vertbodyid, var_420);
                    var_427 = wp::load(var_425, var_flex_vertbodyid, var_426);
                    var_428 = wp::address(var_body_weldid, var_427);
                    var_431 = wp::load(var_428, var_body_weldid, var_430);
                    var_429 = wp::copy(var_431);
                    // if body_dofnum[b] == 3:                                                <L 4925>
                    var_432 = wp::address(var_body_dofnum, var_429);
                    var_436 = wp::load(var_432, var_body_dofnum, var_435);
                    var_434 = (var_436 == var_433);
                    if (var_434) {
                        // da = body_dofadr[b]                                                <L 4926>
                        var_437 = wp::address(var_body_dofadr, var_429);
                        var_440 = wp::load(var_437, var_body_dofadr, var_439);
                        var_438 = wp::copy(var_440);
                        // n_loc = wp.transpose(xmat_in[worldid, b]) @ normal                 <L 4927>
                        var_441 = wp::address(var_xmat_in, var_21, var_429);
                        var_444 = wp::load(var_441, var_xmat_in, var_443);
                        var_442 = wp::transpose(var_444);
                        var_445 = wp::mul(var_442, var_80);
                        // for ax in range(3):                                                <L 4928>
                        // nnz = _add_con_dof(                                                <L 4929>
                        // efm_con_max_dof,                                                   <L 4930>
                        // cid,                                                               <L 4931>
                        // da + ax,                                                           <L 4932>
                        var_447 = wp::add(var_438, var_446);
                        // sgn * ws[j] * n_loc[ax],                                           <L 4933>
                        var_448 = wp::extract(var_414, var_416);
                        var_449 = wp::mul(var_354, var_448);
                        var_450 = wp::extract(var_445, var_446);
                        var_451 = wp::mul(var_449, var_450);
                        // nnz,                                                               <L 4934>
                        // efm_con_dof_out,                                                   <L 4935>
                        // efm_con_val_out,                                                   <L 4936>
                        var_452 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_447, var_451, var_339, var_efm_con_dof_out, var_efm_con_val_out);
                        // nnz = _add_con_dof(                                                <L 4929>
                        // efm_con_max_dof,                                                   <L 4930>
                        // cid,                                                               <L 4931>
                        // da + ax,                                                           <L 4932>
                        var_454 = wp::add(var_438, var_453);
                        // sgn * ws[j] * n_loc[ax],                                           <L 4933>
                        var_455 = wp::extract(var_414, var_416);
                        var_456 = wp::mul(var_354, var_455);
                        var_457 = wp::extract(var_445, var_453);
                        var_458 = wp::mul(var_456, var_457);
                        // nnz,                                                               <L 4934>
                        // efm_con_dof_out,                                                   <L 4935>
                        // efm_con_val_out,                                                   <L 4936>
                        var_459 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_454, var_458, var_452, var_efm_con_dof_out, var_efm_con_val_out);
                        // nnz = _add_con_dof(                                                <L 4929>
                        // efm_con_max_dof,                                                   <L 4930>
                        // cid,                                                               <L 4931>
                        // da + ax,                                                           <L 4932>
                        var_461 = wp::add(var_438, var_460);
                        // sgn * ws[j] * n_loc[ax],                                           <L 4933>
                        var_462 = wp::extract(var_414, var_416);
                        var_463 = wp::mul(var_354, var_462);
                        var_464 = wp::extract(var_445, var_460);
                        var_465 = wp::mul(var_463, var_464);
                        // nnz,                                                               <L 4934>
                        // efm_con_dof_out,                                                   <L 4935>
                        // efm_con_val_out,                                                   <L 4936>
                        var_466 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_461, var_465, var_459, var_efm_con_dof_out, var_efm_con_val_out);
                    }
                    var_467 = wp::where(var_434, var_466, var_339);
                    var_468 = wp::where(var_434, var_438, var_213);
                    var_469 = wp::where(var_434, var_445, var_214);
                    var_470 = wp::where(var_434, var_460, var_215);
                    wp::assign(var_339, var_467);
                    wp::assign(var_211, var_420);
                    wp::assign(var_212, var_429);
                    wp::assign(var_213, var_468);
                    wp::assign(var_214, var_469);
                    wp::assign(var_215, var_470);
                    goto start_for_10;
                end_for_10:;
            }
            var_471 = wp::where(var_402, var_404, var_146);
            var_472 = wp::where(var_402, var_408, var_150);
            var_473 = wp::where(var_402, var_411, var_153);
            var_474 = wp::where(var_402, var_414, var_156);
            var_475 = wp::where(var_402, var_416, var_158);
        }
        var_476 = wp::where(var_356, var_397, var_339);
        var_477 = wp::where(var_356, var_358, var_211);
        var_478 = wp::where(var_356, var_365, var_212);
        var_479 = wp::where(var_356, var_398, var_213);
        var_480 = wp::where(var_356, var_399, var_214);
        var_481 = wp::where(var_356, var_400, var_215);
        var_482 = wp::where(var_356, var_146, var_471);
        var_483 = wp::where(var_356, var_150, var_472);
        var_484 = wp::where(var_356, var_153, var_473);
        var_485 = wp::where(var_356, var_156, var_474);
        var_486 = wp::where(var_356, var_158, var_475);
        // (                                                                                  <L 4939>
        // ) = support.rod_contact_side_params(                                               <L 4955>
        // jnt_dofadr,                                                                        <L 4956>
        // geom_type,                                                                         <L 4957>
        // flex_vertadr,                                                                      <L 4958>
        // flex_elemadr,                                                                      <L 4959>
        // flex_elemnum,                                                                      <L 4960>
        // flex_elemdataadr,                                                                  <L 4961>
        // flex_plasticadr,                                                                   <L 4962>
        // flex_vertbodyid,                                                                   <L 4963>
        // flex_elem,                                                                         <L 4964>
        // flex_rod_has_twist,                                                                <L 4965>
        // flex_rod_edgeadr,                                                                  <L 4966>
        // flex_rod_edgenum,                                                                  <L 4967>
        // flex_rodedge_jnt,                                                                  <L 4968>
        // flex_elem_rodedge,                                                                 <L 4969>
        // flex_vert_rodelem,                                                                 <L 4970>
        // plastic_in,                                                                        <L 4971>
        // flexvert_xpos_in,                                                                  <L 4972>
        // worldid,                                                                           <L 4973>
        // side,                                                                              <L 4974>
        // geom_pair,                                                                         <L 4975>
        // flex_pair,                                                                         <L 4976>
        // elem_pair,                                                                         <L 4977>
        // vert_pair,                                                                         <L 4978>
        // gap,                                                                               <L 4979>
        // pos,                                                                               <L 4980>
        // normal,                                                                            <L 4981>
        rod_contact_side_params_0(var_jnt_dofadr, var_geom_type, var_flex_vertadr, var_flex_elemadr, var_flex_elemnum, var_flex_elemdataadr, var_flex_plasticadr, var_flex_vertbodyid, var_flex_elem, var_flex_rod_has_twist, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_jnt, var_flex_elem_rodedge, var_flex_vert_rodelem, var_plastic_in, var_flexvert_xpos_in, var_21, var_340, var_34, var_38, var_42, var_46, var_71, var_75, var_80, var_487, var_488, var_489, var_490, var_491, var_492, var_493, var_494, var_495, var_496, var_497, var_498, var_499, var_500, var_501);
        // if dof_twist >= 0:                                                                 <L 4983>
        var_503 = (var_487 >= var_502);
        if (var_503) {
            // nnz = _add_con_dof(                                                            <L 4984>
            // efm_con_max_dof,                                                               <L 4985>
            // cid,                                                                           <L 4986>
            // dof_twist,                                                                     <L 4987>
            // wp.dot(normal, dp_twist),                                                      <L 4988>
            var_504 = wp::dot(var_80, var_488);
            // nnz,                                                                           <L 4989>
            // efm_con_dof_out,                                                               <L 4990>
            // efm_con_val_out,                                                               <L 4991>
            var_505 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_487, var_504, var_476, var_efm_con_dof_out, var_efm_con_val_out);
        }
        var_506 = wp::where(var_503, var_505, var_476);
        // if active_rod:                                                                     <L 4993>
        var_507 = wp::copy(var_490);
        if (var_507) {
            // for ep in range(2):                                                            <L 4994>
            // bk = b1_rod if ep == 1 else b0_rod                                             <L 4995>
            var_510 = (var_508 == var_509);
            if (var_510) {
            }
            else {
            }
            var_511 = wp::where(var_510, var_492, var_491);
            // xk = x1_rod if ep == 1 else x0_rod                                             <L 4996>
            var_513 = (var_508 == var_512);
            if (var_513) {
            }
            else {
            }
            var_514 = wp::where(var_513, var_494, var_493);
            // wk = w1_rod if ep == 1 else w0_rod                                             <L 4997>
            var_516 = (var_508 == var_515);
            if (var_516) {
            }
            else {
            }
            var_517 = wp::where(var_516, var_496, var_495);
            // esgn = 1.0 if ep == 1 else -1.0                                                <L 4998>
            var_519 = (var_508 == var_518);
            if (var_519) {
            }
            else {
            }
            var_522 = wp::where(var_519, var_520, var_521);
            // xk_off = xk - subtree_com_in[worldid, body_rootid[bk]]                         <L 4999>
            var_523 = wp::address(var_body_rootid, var_511);
            var_525 = wp::load(var_523, var_body_rootid, var_524);
            var_526 = wp::address(var_subtree_com_in, var_21, var_525);
            var_529 = wp::load(var_526, var_subtree_com_in, var_528);
            var_527 = wp::sub(var_514, var_529);
            // con_minus_xk = pos - xk                                                        <L 5000>
            var_530 = wp::sub(var_75, var_514);
            // bw = body_weldid[bk]                                                           <L 5001>
            var_531 = wp::address(var_body_weldid, var_511);
            var_534 = wp::load(var_531, var_body_weldid, var_533);
            var_532 = wp::copy(var_534);
            // da_k = body_dofadr[bw] + body_dofnum[bw] - 1                                   <L 5002>
            var_535 = wp::address(var_body_dofadr, var_532);
            var_536 = wp::address(var_body_dofnum, var_532);
            var_539 = wp::load(var_535, var_body_dofadr, var_538);
            var_541 = wp::load(var_536, var_body_dofnum, var_540);
            var_537 = wp::add(var_539, var_541);
            var_543 = wp::sub(var_537, var_542);
            // while da_k >= 0:                                                               <L 5003>
            start_while_12:;
            var_545 = (var_543 >= var_544);
            if ((var_545) == false) goto end_while_12;
                // dp_k, _dr_k = support.rod_contact_dof_delta(                               <L 5004>
                // cdof_in[worldid, da_k],                                                    <L 5005>
                var_546 = wp::address(var_cdof_in, var_21, var_543);
                // xk_off,                                                                    <L 5006>
                // con_minus_xk,                                                              <L 5007>
                // t_rod,                                                                     <L 5008>
                // dvec_rod,                                                                  <L 5009>
                // t_cross_r_rod,                                                             <L 5010>
                // g_psi_rod,                                                                 <L 5011>
                // sgn * wk,                                                                  <L 5012>
                var_547 = wp::mul(var_354, var_517);
                // sgn * esgn,                                                                <L 5013>
                var_548 = wp::mul(var_354, var_522);
                // inv_le_rod,                                                                <L 5014>
                var_552 = wp::load(var_546, var_cdof_in, var_551);
                rod_contact_dof_delta_0(var_552, var_527, var_530, var_498, var_499, var_500, var_501, var_547, var_548, var_497, var_549, var_550);
                // nnz = _add_con_dof(                                                        <L 5016>
                // efm_con_max_dof,                                                           <L 5017>
                // cid,                                                                       <L 5018>
                // da_k,                                                                      <L 5019>
                // wp.dot(normal, dp_k),                                                      <L 5020>
                var_553 = wp::dot(var_80, var_549);
                // nnz,                                                                       <L 5021>
                // efm_con_dof_out,                                                           <L 5022>
                // efm_con_val_out,                                                           <L 5023>
                var_554 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_543, var_553, var_506, var_efm_con_dof_out, var_efm_con_val_out);
                // da_k = dof_parentid[da_k]                                                  <L 5025>
                var_555 = wp::address(var_dof_parentid, var_543);
                var_558 = wp::load(var_555, var_dof_parentid, var_557);
                var_556 = wp::copy(var_558);
                wp::assign(var_506, var_554);
                wp::assign(var_543, var_556);
                wp::assign(var_278, var_549);
                wp::assign(var_279, var_550);
    goto start_while_12;
    end_while_12:;
            // bk = b1_rod if ep == 1 else b0_rod                                             <L 4995>
            var_561 = (var_559 == var_560);
            if (var_561) {
            }
            else {
            }
            var_562 = wp::where(var_561, var_492, var_491);
            // xk = x1_rod if ep == 1 else x0_rod                                             <L 4996>
            var_564 = (var_559 == var_563);
            if (var_564) {
            }
            else {
            }
            var_565 = wp::where(var_564, var_494, var_493);
            // wk = w1_rod if ep == 1 else w0_rod                                             <L 4997>
            var_567 = (var_559 == var_566);
            if (var_567) {
            }
            else {
            }
            var_568 = wp::where(var_567, var_496, var_495);
            // esgn = 1.0 if ep == 1 else -1.0                                                <L 4998>
            var_570 = (var_559 == var_569);
            if (var_570) {
            }
            else {
            }
            var_573 = wp::where(var_570, var_571, var_572);
            // xk_off = xk - subtree_com_in[worldid, body_rootid[bk]]                         <L 4999>
            var_574 = wp::address(var_body_rootid, var_562);
            var_576 = wp::load(var_574, var_body_rootid, var_575);
            var_577 = wp::address(var_subtree_com_in, var_21, var_576);
            var_580 = wp::load(var_577, var_subtree_com_in, var_579);
            var_578 = wp::sub(var_565, var_580);
            // con_minus_xk = pos - xk                                                        <L 5000>
            var_581 = wp::sub(var_75, var_565);
            // bw = body_weldid[bk]                                                           <L 5001>
            var_582 = wp::address(var_body_weldid, var_562);
            var_585 = wp::load(var_582, var_body_weldid, var_584);
            var_583 = wp::copy(var_585);
            // da_k = body_dofadr[bw] + body_dofnum[bw] - 1                                   <L 5002>
            var_586 = wp::address(var_body_dofadr, var_583);
            var_587 = wp::address(var_body_dofnum, var_583);
            var_590 = wp::load(var_586, var_body_dofadr, var_589);
            var_592 = wp::load(var_587, var_body_dofnum, var_591);
            var_588 = wp::add(var_590, var_592);
            var_594 = wp::sub(var_588, var_593);
            // while da_k >= 0:                                                               <L 5003>
            start_while_14:;
            var_596 = (var_594 >= var_595);
            if ((var_596) == false) goto end_while_14;
                // dp_k, _dr_k = support.rod_contact_dof_delta(                               <L 5004>
                // cdof_in[worldid, da_k],                                                    <L 5005>
                var_597 = wp::address(var_cdof_in, var_21, var_594);
                // xk_off,                                                                    <L 5006>
                // con_minus_xk,                                                              <L 5007>
                // t_rod,                                                                     <L 5008>
                // dvec_rod,                                                                  <L 5009>
                // t_cross_r_rod,                                                             <L 5010>
                // g_psi_rod,                                                                 <L 5011>
                // sgn * wk,                                                                  <L 5012>
                var_598 = wp::mul(var_354, var_568);
                // sgn * esgn,                                                                <L 5013>
                var_599 = wp::mul(var_354, var_573);
                // inv_le_rod,                                                                <L 5014>
                var_603 = wp::load(var_597, var_cdof_in, var_602);
                rod_contact_dof_delta_0(var_603, var_578, var_581, var_498, var_499, var_500, var_501, var_598, var_599, var_497, var_600, var_601);
                // nnz = _add_con_dof(                                                        <L 5016>
                // efm_con_max_dof,                                                           <L 5017>
                // cid,                                                                       <L 5018>
                // da_k,                                                                      <L 5019>
                // wp.dot(normal, dp_k),                                                      <L 5020>
                var_604 = wp::dot(var_80, var_600);
                // nnz,                                                                       <L 5021>
                // efm_con_dof_out,                                                           <L 5022>
                // efm_con_val_out,                                                           <L 5023>
                var_605 = _add_con_dof_0(var_efm_con_max_dof, var_0, var_594, var_604, var_506, var_efm_con_dof_out, var_efm_con_val_out);
                // da_k = dof_parentid[da_k]                                                  <L 5025>
                var_606 = wp::address(var_dof_parentid, var_594);
                var_609 = wp::load(var_606, var_dof_parentid, var_608);
                var_607 = wp::copy(var_609);
                wp::assign(var_506, var_605);
                wp::assign(var_594, var_607);
                wp::assign(var_278, var_600);
                wp::assign(var_279, var_601);
    goto start_while_14;
    end_while_14:;
        }
        var_610 = wp::where(var_507, var_559, var_288);
        var_611 = wp::where(var_507, var_562, var_291);
        var_612 = wp::where(var_507, var_565, var_294);
        var_613 = wp::where(var_507, var_568, var_297);
        var_614 = wp::where(var_507, var_573, var_302);
        var_615 = wp::where(var_507, var_578, var_307);
        var_616 = wp::where(var_507, var_581, var_310);
        var_617 = wp::where(var_507, var_583, var_312);
        var_618 = wp::where(var_507, var_594, var_323);
    }
    var_619 = wp::where(var_347, var_506, var_339);
    var_620 = wp::where(var_347, var_348, var_93);
    var_621 = wp::where(var_347, var_349, var_94);
    var_622 = wp::where(var_347, var_354, var_99);
    var_623 = wp::where(var_347, var_477, var_211);
    var_624 = wp::where(var_347, var_478, var_212);
    var_625 = wp::where(var_347, var_479, var_213);
    var_626 = wp::where(var_347, var_480, var_214);
    var_627 = wp::where(var_347, var_481, var_215);
    var_628 = wp::where(var_347, var_482, var_146);
    var_629 = wp::where(var_347, var_483, var_150);
    var_630 = wp::where(var_347, var_484, var_153);
    var_631 = wp::where(var_347, var_485, var_156);
    var_632 = wp::where(var_347, var_486, var_158);
    var_633 = wp::where(var_347, var_487, var_216);
    var_634 = wp::where(var_347, var_488, var_217);
    var_635 = wp::where(var_347, var_489, var_218);
    var_636 = wp::where(var_347, var_490, var_219);
    var_637 = wp::where(var_347, var_491, var_220);
    var_638 = wp::where(var_347, var_492, var_221);
    var_639 = wp::where(var_347, var_493, var_222);
    var_640 = wp::where(var_347, var_494, var_223);
    var_641 = wp::where(var_347, var_495, var_224);
    var_642 = wp::where(var_347, var_496, var_225);
    var_643 = wp::where(var_347, var_497, var_226);
    var_644 = wp::where(var_347, var_498, var_227);
    var_645 = wp::where(var_347, var_499, var_228);
    var_646 = wp::where(var_347, var_500, var_229);
    var_647 = wp::where(var_347, var_501, var_230);
    var_648 = wp::where(var_347, var_610, var_288);
    var_649 = wp::where(var_347, var_611, var_291);
    var_650 = wp::where(var_347, var_612, var_294);
    var_651 = wp::where(var_347, var_613, var_297);
    var_652 = wp::where(var_347, var_614, var_302);
    var_653 = wp::where(var_347, var_615, var_307);
    var_654 = wp::where(var_347, var_616, var_310);
    var_655 = wp::where(var_347, var_617, var_312);
    var_656 = wp::where(var_347, var_618, var_323);
    // real_nnz = int(0)                                                                      <L 5028>
    var_658 = wp::int(var_657);
    // for idx in range(nnz):                                                                 <L 5029>
    var_659 = wp::range(var_619);
    start_for_16:;
        if (iter_cmp(var_659) == 0) goto end_for_16;
        var_660 = wp::iter_next(var_659);
        // if wp.abs(efm_con_val_out[cid, idx]) > 1e-12:                                      <L 5030>
        var_661 = wp::address(var_efm_con_val_out, var_0, var_660);
        var_664 = wp::load(var_661, var_efm_con_val_out, var_663);
        var_662 = wp::abs(var_664);
        var_666 = (var_662 > var_665);
        if (var_666) {
            // if real_nnz != idx:                                                            <L 5031>
            var_667 = (var_658 != var_660);
            if (var_667) {
                // efm_con_dof_out[cid, real_nnz] = efm_con_dof_out[cid, idx]                 <L 5032>
                var_668 = wp::address(var_efm_con_dof_out, var_0, var_660);
                var_671 = wp::load(var_668, var_efm_con_dof_out, var_670);
                var_669 = wp::copy(var_671);
                wp::array_store(var_efm_con_dof_out, var_0, var_658, var_669);
                // efm_con_val_out[cid, real_nnz] = efm_con_val_out[cid, idx]                 <L 5033>
                var_672 = wp::address(var_efm_con_val_out, var_0, var_660);
                var_675 = wp::load(var_672, var_efm_con_val_out, var_674);
                var_673 = wp::copy(var_675);
                wp::array_store(var_efm_con_val_out, var_0, var_658, var_673);
            }
            // real_nnz += 1                                                                  <L 5034>
            var_677 = wp::add(var_658, var_676);
        }
        var_678 = wp::where(var_666, var_677, var_658);
        wp::assign(var_658, var_678);
        goto start_for_16;
    end_for_16:;
    // efm_con_nnz_out[cid] = real_nnz                                                        <L 5036>
    wp::array_store(var_efm_con_nnz_out, var_0, var_658);
    // if real_nnz > 0:                                                                       <L 5037>
    var_680 = (var_658 > var_679);
    if (var_680) {
        // efm_con_force_out[cid] = -k * wp.min(gap, float(0.0))                              <L 5038>
        var_681 = wp::neg(var_61);
        var_683 = wp::float(var_682);
        var_684 = wp::min(var_71, var_683);
        var_685 = wp::mul(var_681, var_684);
        wp::array_store(var_efm_con_force_out, var_0, var_685);
        // efm_con_scale_out[cid] = timestep * timestep * k                                   <L 5039>
        var_686 = wp::mul(var_30, var_30);
        var_687 = wp::mul(var_686, var_61);
        wp::array_store(var_efm_con_scale_out, var_0, var_687);
    }
    else {
        // efm_con_force_out[cid] = float(0.0)                                                <L 5041>
        var_689 = wp::float(var_688);
        wp::array_store(var_efm_con_force_out, var_0, var_689);
        // efm_con_scale_out[cid] = float(0.0)                                                <L 5042>
        var_691 = wp::float(var_690);
        wp::array_store(var_efm_con_scale_out, var_0, var_691);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _eff_contact_build_83fda232_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__eff_contact_build_83fda232 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _eff_contact_build_83fda232_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _eff_contact_build_83fda232_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _eff_contact_build_83fda232_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__eff_contact_build_83fda232 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _eff_contact_build_83fda232_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _eff_contact_build_83fda232_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__eff_contact_build_83fda232 *_wp_args)
{
    _eff_contact_build_83fda232_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__flex_hessian_clear_93e33936 {
    wp::int32 nflexvert;
    wp::int32 nflexedge;
    wp::array_t<wp::int32> flex_edgeflexid;
    wp::array_t<wp::int32> flex_vertflexid;
    wp::array_t<bool> flex_hessian_valid_in;
    wp::array_t<wp::vec_t<6, wp::float32>> flexvert_hessian_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> flexedge_hessian_out;
};


template <bool wp_linear_contiguous>
static void _flex_hessian_clear_93e33936_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__flex_hessian_clear_93e33936 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nflexvert = _wp_args->nflexvert;
    wp::int32 var_nflexedge = _wp_args->nflexedge;
    wp::array_t<wp::int32> var_flex_edgeflexid = _wp_args->flex_edgeflexid;
    wp::array_t<wp::int32> var_flex_vertflexid = _wp_args->flex_vertflexid;
    wp::array_t<bool> var_flex_hessian_valid_in = _wp_args->flex_hessian_valid_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_flexvert_hessian_out = _wp_args->flexvert_hessian_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_flexedge_hessian_out = _wp_args->flexedge_hessian_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    bool var_2;
    wp::int32* var_3;
    wp::int32 var_4;
    const wp::int32 var_5 = 1;
    wp::int32 var_6;
    bool var_7;
    const wp::int32 var_8 = 0;
    bool var_9;
    bool* var_10;
    bool var_11;
    const wp::int32 var_12 = 2;
    bool var_13;
    const wp::float32 var_14 = 0.0;
    const wp::float32 var_15 = 0.0;
    const wp::float32 var_16 = 0.0;
    const wp::float32 var_17 = 0.0;
    const wp::float32 var_18 = 0.0;
    const wp::float32 var_19 = 0.0;
    wp::vec_t<6, wp::float32> var_20;
    bool var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    bool var_26;
    const wp::int32 var_27 = 0;
    bool var_28;
    bool* var_29;
    bool var_30;
    const wp::int32 var_31 = 2;
    bool var_32;
    const wp::float32 var_33 = 0.0;
    const wp::float32 var_34 = 0.0;
    const wp::float32 var_35 = 0.0;
    const wp::float32 var_36 = 0.0;
    const wp::float32 var_37 = 0.0;
    const wp::float32 var_38 = 0.0;
    const wp::float32 var_39 = 0.0;
    const wp::float32 var_40 = 0.0;
    const wp::float32 var_41 = 0.0;
    wp::mat_t<3, 3, wp::float32> var_42;
    //---------
    // forward
    // def _flex_hessian_clear(                                                               <L 2614>
    // worldid, tid = wp.tid()                                                                <L 2626>
    builtin_tid2d(var_0, var_1);
    // if tid < nflexvert:                                                                    <L 2627>
    var_2 = (var_1 < var_nflexvert);
    if (var_2) {
        // f_v = flex_vertflexid[tid]                                                         <L 2628>
        var_3 = wp::address(var_flex_vertflexid, var_1);
        var_6 = wp::load(var_3, var_flex_vertflexid, var_5);
        var_4 = wp::copy(var_6);
        // if f_v >= 0 and not flex_hessian_valid_in[worldid, f_v]:                           <L 2629>
        var_9 = (var_4 >= var_8);
        var_7 = var_9;
        if (var_7) {
            var_10 = wp::address(var_flex_hessian_valid_in, var_0, var_4);
            var_13 = wp::load(var_10, var_flex_hessian_valid_in, var_12);
            var_11 = wp::unot(var_13);
            var_7 = var_7 && var_11;
        }
        if (var_7) {
            // flexvert_hessian_out[worldid, tid] = vec6(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)        <L 2630>
            var_20 = wp::vec_t<6, wp::float32>({var_14, var_15, var_16, var_17, var_18, var_19});
            wp::array_store(var_flexvert_hessian_out, var_0, var_1, var_20);
        }
    }
    // if tid < nflexedge:                                                                    <L 2631>
    var_21 = (var_1 < var_nflexedge);
    if (var_21) {
        // f_e = flex_edgeflexid[tid]                                                         <L 2632>
        var_22 = wp::address(var_flex_edgeflexid, var_1);
        var_25 = wp::load(var_22, var_flex_edgeflexid, var_24);
        var_23 = wp::copy(var_25);
        // if f_e >= 0 and not flex_hessian_valid_in[worldid, f_e]:                           <L 2633>
        var_28 = (var_23 >= var_27);
        var_26 = var_28;
        if (var_26) {
            var_29 = wp::address(var_flex_hessian_valid_in, var_0, var_23);
            var_32 = wp::load(var_29, var_flex_hessian_valid_in, var_31);
            var_30 = wp::unot(var_32);
            var_26 = var_26 && var_30;
        }
        if (var_26) {
            // flexedge_hessian_out[worldid, tid] = wp.mat33(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)       <L 2634>
            var_42 = wp::mat_t<3, 3, wp::float32>(var_33, var_34, var_35, var_36, var_37, var_38, var_39, var_40, var_41);
            wp::array_store(var_flexedge_hessian_out, var_0, var_1, var_42);
        }
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _flex_hessian_clear_93e33936_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_hessian_clear_93e33936 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _flex_hessian_clear_93e33936_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _flex_hessian_clear_93e33936_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _flex_hessian_clear_93e33936_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_hessian_clear_93e33936 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _flex_hessian_clear_93e33936_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _flex_hessian_clear_93e33936_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__flex_hessian_clear_93e33936 *_wp_args)
{
    _flex_hessian_clear_93e33936_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__spring_damper_dof_passive_c50a4c3d {
    wp::int32 opt_disableflags;
    wp::array_t<wp::float32> qpos_spring;
    wp::array_t<wp::int32> jnt_type;
    wp::array_t<wp::int32> jnt_qposadr;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::int32> jnt_actuatorid;
    wp::array_t<wp::int32> jnt_plasticadr;
    wp::array_t<wp::float32> jnt_stiffness;
    wp::array_t<wp::vec_t<2, wp::float32>> jnt_stiffnesspoly;
    wp::array_t<wp::float32> dof_damping;
    wp::array_t<wp::vec_t<2, wp::float32>> dof_dampingpoly;
    wp::array_t<wp::int32> actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> actuator_trnid;
    wp::array_t<wp::float32> actuator_damping;
    wp::array_t<wp::vec_t<2, wp::float32>> actuator_dampingpoly;
    wp::array_t<wp::vec_t<6, wp::float32>> actuator_gear;
    wp::array_t<wp::float32> qpos_in;
    wp::array_t<wp::float32> qvel_in;
    wp::array_t<wp::float32> plastic_in;
    wp::array_t<wp::float32> qfrc_spring_out;
    wp::array_t<wp::float32> qfrc_damper_out;
};


template <bool wp_linear_contiguous>
static void _spring_damper_dof_passive_c50a4c3d_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__spring_damper_dof_passive_c50a4c3d *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_opt_disableflags = _wp_args->opt_disableflags;
    wp::array_t<wp::float32> var_qpos_spring = _wp_args->qpos_spring;
    wp::array_t<wp::int32> var_jnt_type = _wp_args->jnt_type;
    wp::array_t<wp::int32> var_jnt_qposadr = _wp_args->jnt_qposadr;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::int32> var_jnt_actuatorid = _wp_args->jnt_actuatorid;
    wp::array_t<wp::int32> var_jnt_plasticadr = _wp_args->jnt_plasticadr;
    wp::array_t<wp::float32> var_jnt_stiffness = _wp_args->jnt_stiffness;
    wp::array_t<wp::vec_t<2, wp::float32>> var_jnt_stiffnesspoly = _wp_args->jnt_stiffnesspoly;
    wp::array_t<wp::float32> var_dof_damping = _wp_args->dof_damping;
    wp::array_t<wp::vec_t<2, wp::float32>> var_dof_dampingpoly = _wp_args->dof_dampingpoly;
    wp::array_t<wp::int32> var_actuator_trntype = _wp_args->actuator_trntype;
    wp::array_t<wp::vec_t<2, wp::int32>> var_actuator_trnid = _wp_args->actuator_trnid;
    wp::array_t<wp::float32> var_actuator_damping = _wp_args->actuator_damping;
    wp::array_t<wp::vec_t<2, wp::float32>> var_actuator_dampingpoly = _wp_args->actuator_dampingpoly;
    wp::array_t<wp::vec_t<6, wp::float32>> var_actuator_gear = _wp_args->actuator_gear;
    wp::array_t<wp::float32> var_qpos_in = _wp_args->qpos_in;
    wp::array_t<wp::float32> var_qvel_in = _wp_args->qvel_in;
    wp::array_t<wp::float32> var_plastic_in = _wp_args->plastic_in;
    wp::array_t<wp::float32> var_qfrc_spring_out = _wp_args->qfrc_spring_out;
    wp::array_t<wp::float32> var_qfrc_damper_out = _wp_args->qfrc_damper_out;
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
    wp::shape_t* var_10;
    const wp::int32 var_11 = 0;
    wp::int32 var_12;
    wp::shape_t var_13;
    wp::int32 var_14;
    wp::float32* var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::shape_t* var_19;
    const wp::int32 var_20 = 0;
    wp::int32 var_21;
    wp::shape_t var_22;
    wp::int32 var_23;
    wp::vec_t<2, wp::float32>* var_24;
    wp::vec_t<2, wp::float32> var_25;
    const wp::int32 var_26 = 2;
    wp::vec_t<2, wp::float32> var_27;
    bool var_28;
    bool var_29;
    const wp::float32 var_30 = 0.0;
    bool var_31;
    const wp::int32 var_32 = 0;
    wp::float32 var_33;
    const wp::float32 var_34 = 0.0;
    bool var_35;
    const wp::int32 var_36 = 1;
    wp::float32 var_37;
    const wp::float32 var_38 = 0.0;
    bool var_39;
    const wp::int32 var_40 = 32;
    wp::int32 var_41;
    bool var_42;
    const wp::int32 var_43 = 1;
    const wp::int32 var_44 = 0;
    bool var_45;
    const wp::int32 var_46 = 6;
    const wp::int32 var_47 = 1;
    bool var_48;
    const wp::int32 var_49 = 3;
    wp::int32 var_50;
    wp::int32 var_51;
    const wp::int32 var_52 = 64;
    wp::int32 var_53;
    wp::range_t var_54;
    wp::int32 var_55;
    const wp::float32 var_56 = 0.0;
    wp::int32 var_57;
    wp::shape_t* var_58;
    const wp::int32 var_59 = 0;
    wp::int32 var_60;
    wp::shape_t var_61;
    wp::int32 var_62;
    wp::shape_t* var_63;
    const wp::int32 var_64 = 0;
    wp::int32 var_65;
    wp::shape_t var_66;
    wp::int32 var_67;
    const wp::int32 var_68 = 3;
    const wp::int32 var_69 = 3;
    wp::int32* var_70;
    wp::float32 var_71;
    wp::vec_t<2, wp::float32> var_72;
    const wp::int32 var_73 = 1;
    wp::int32 var_74;
    wp::range_t var_75;
    wp::int32 var_76;
    wp::int32 var_77;
    wp::float32* var_78;
    wp::float32 var_79;
    const wp::int32 var_80 = 2;
    wp::float32 var_81;
    wp::int32 var_82;
    wp::vec_t<2, wp::float32>* var_83;
    wp::vec_t<2, wp::float32> var_84;
    const wp::int32 var_85 = 2;
    wp::vec_t<2, wp::float32> var_86;
    bool var_87;
    const wp::float32 var_88 = 0.0;
    bool var_89;
    const wp::int32 var_90 = 0;
    wp::float32 var_91;
    const wp::float32 var_92 = 0.0;
    bool var_93;
    const wp::int32 var_94 = 1;
    wp::float32 var_95;
    const wp::float32 var_96 = 0.0;
    bool var_97;
    wp::int32 var_98;
    wp::float32* var_99;
    wp::float32 var_100;
    const wp::int32 var_101 = 2;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::int32 var_104 = 1;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::int32 var_107;
    const wp::float32 var_108 = 0.0;
    wp::int32 var_109;
    wp::int32 var_110;
    bool var_111;
    wp::range_t var_112;
    wp::int32 var_113;
    const wp::float32 var_114 = 0.0;
    wp::int32 var_115;
    wp::int32 var_116;
    wp::int32* var_117;
    wp::int32 var_118;
    const wp::int32 var_119 = 1;
    wp::int32 var_120;
    wp::shape_t* var_121;
    const wp::int32 var_122 = 0;
    wp::int32 var_123;
    wp::shape_t var_124;
    wp::int32 var_125;
    wp::int32* var_126;
    wp::int32 var_127;
    const wp::int32 var_128 = 1;
    wp::int32 var_129;
    const wp::int32 var_130 = 0;
    bool var_131;
    const wp::int32 var_132 = 0;
    wp::int32 var_133;
    wp::float32* var_134;
    const wp::int32 var_135 = 1;
    wp::int32 var_136;
    wp::float32* var_137;
    const wp::int32 var_138 = 2;
    wp::int32 var_139;
    wp::float32* var_140;
    wp::vec_t<3, wp::float32> var_141;
    const wp::int32 var_142 = 2;
    wp::float32 var_143;
    const wp::int32 var_144 = 2;
    wp::float32 var_145;
    const wp::int32 var_146 = 2;
    wp::float32 var_147;
    const wp::int32 var_148 = 3;
    wp::int32 var_149;
    wp::float32* var_150;
    const wp::int32 var_151 = 4;
    wp::int32 var_152;
    wp::float32* var_153;
    const wp::int32 var_154 = 5;
    wp::int32 var_155;
    wp::float32* var_156;
    const wp::int32 var_157 = 6;
    wp::int32 var_158;
    wp::float32* var_159;
    wp::quat_t<wp::float32> var_160;
    const wp::int32 var_161 = 2;
    wp::float32 var_162;
    const wp::int32 var_163 = 2;
    wp::float32 var_164;
    const wp::int32 var_165 = 2;
    wp::float32 var_166;
    const wp::int32 var_167 = 2;
    wp::float32 var_168;
    const wp::int32 var_169 = 0;
    wp::int32 var_170;
    wp::float32* var_171;
    const wp::int32 var_172 = 0;
    wp::float32 var_173;
    wp::float32 var_174;
    const wp::int32 var_175 = 2;
    wp::float32 var_176;
    const wp::int32 var_177 = 1;
    wp::int32 var_178;
    wp::float32* var_179;
    const wp::int32 var_180 = 1;
    wp::float32 var_181;
    wp::float32 var_182;
    const wp::int32 var_183 = 2;
    wp::float32 var_184;
    const wp::int32 var_185 = 2;
    wp::int32 var_186;
    wp::float32* var_187;
    const wp::int32 var_188 = 2;
    wp::float32 var_189;
    wp::float32 var_190;
    const wp::int32 var_191 = 2;
    wp::float32 var_192;
    wp::vec_t<3, wp::float32> var_193;
    wp::float32 var_194;
    const wp::int32 var_195 = 0;
    wp::float32 var_196;
    wp::float32 var_197;
    const wp::int32 var_198 = 0;
    wp::float32 var_199;
    wp::float32 var_200;
    const wp::int32 var_201 = 0;
    wp::int32 var_202;
    wp::float32 var_203;
    const wp::int32 var_204 = 1;
    wp::float32 var_205;
    wp::float32 var_206;
    const wp::int32 var_207 = 1;
    wp::int32 var_208;
    wp::float32 var_209;
    const wp::int32 var_210 = 2;
    wp::float32 var_211;
    wp::float32 var_212;
    const wp::int32 var_213 = 2;
    wp::int32 var_214;
    const wp::int32 var_215 = 3;
    wp::int32 var_216;
    wp::float32* var_217;
    const wp::int32 var_218 = 4;
    wp::int32 var_219;
    wp::float32* var_220;
    const wp::int32 var_221 = 5;
    wp::int32 var_222;
    wp::float32* var_223;
    const wp::int32 var_224 = 6;
    wp::int32 var_225;
    wp::float32* var_226;
    wp::quat_t<wp::float32> var_227;
    const wp::int32 var_228 = 2;
    wp::float32 var_229;
    const wp::int32 var_230 = 2;
    wp::float32 var_231;
    const wp::int32 var_232 = 2;
    wp::float32 var_233;
    const wp::int32 var_234 = 2;
    wp::float32 var_235;
    wp::quat_t<wp::float32> var_236;
    wp::vec_t<3, wp::float32> var_237;
    wp::float32 var_238;
    const wp::int32 var_239 = 0;
    wp::float32 var_240;
    wp::float32 var_241;
    const wp::int32 var_242 = 0;
    wp::float32 var_243;
    wp::float32 var_244;
    const wp::int32 var_245 = 3;
    wp::int32 var_246;
    wp::float32 var_247;
    const wp::int32 var_248 = 1;
    wp::float32 var_249;
    wp::float32 var_250;
    const wp::int32 var_251 = 4;
    wp::int32 var_252;
    wp::float32 var_253;
    const wp::int32 var_254 = 2;
    wp::float32 var_255;
    wp::float32 var_256;
    const wp::int32 var_257 = 5;
    wp::int32 var_258;
    const wp::int32 var_259 = 1;
    bool var_260;
    const wp::int32 var_261 = 0;
    wp::int32 var_262;
    wp::float32* var_263;
    const wp::int32 var_264 = 1;
    wp::int32 var_265;
    wp::float32* var_266;
    const wp::int32 var_267 = 2;
    wp::int32 var_268;
    wp::float32* var_269;
    const wp::int32 var_270 = 3;
    wp::int32 var_271;
    wp::float32* var_272;
    wp::quat_t<wp::float32> var_273;
    const wp::int32 var_274 = 2;
    wp::float32 var_275;
    const wp::int32 var_276 = 2;
    wp::float32 var_277;
    const wp::int32 var_278 = 2;
    wp::float32 var_279;
    const wp::int32 var_280 = 2;
    wp::float32 var_281;
    wp::quat_t<wp::float32> var_282;
    const wp::int32 var_283 = 0;
    bool var_284;
    const wp::int32 var_285 = 0;
    wp::int32 var_286;
    wp::float32* var_287;
    const wp::int32 var_288 = 1;
    wp::int32 var_289;
    wp::float32* var_290;
    const wp::int32 var_291 = 2;
    wp::int32 var_292;
    wp::float32* var_293;
    const wp::int32 var_294 = 3;
    wp::int32 var_295;
    wp::float32* var_296;
    wp::quat_t<wp::float32> var_297;
    const wp::int32 var_298 = 2;
    wp::float32 var_299;
    const wp::int32 var_300 = 2;
    wp::float32 var_301;
    const wp::int32 var_302 = 2;
    wp::float32 var_303;
    const wp::int32 var_304 = 2;
    wp::float32 var_305;
    const wp::int32 var_306 = 0;
    wp::int32 var_307;
    wp::float32* var_308;
    const wp::int32 var_309 = 1;
    wp::int32 var_310;
    wp::float32* var_311;
    const wp::int32 var_312 = 2;
    wp::int32 var_313;
    wp::float32* var_314;
    const wp::int32 var_315 = 3;
    wp::int32 var_316;
    wp::float32* var_317;
    wp::quat_t<wp::float32> var_318;
    const wp::int32 var_319 = 2;
    wp::float32 var_320;
    const wp::int32 var_321 = 2;
    wp::float32 var_322;
    const wp::int32 var_323 = 2;
    wp::float32 var_324;
    const wp::int32 var_325 = 2;
    wp::float32 var_326;
    wp::quat_t<wp::float32> var_327;
    wp::vec_t<3, wp::float32> var_328;
    wp::float32 var_329;
    const wp::int32 var_330 = 0;
    wp::float32 var_331;
    wp::float32 var_332;
    const wp::int32 var_333 = 0;
    wp::float32 var_334;
    wp::float32 var_335;
    const wp::int32 var_336 = 0;
    wp::int32 var_337;
    wp::float32 var_338;
    const wp::int32 var_339 = 1;
    wp::float32 var_340;
    wp::float32 var_341;
    const wp::int32 var_342 = 1;
    wp::int32 var_343;
    wp::float32 var_344;
    const wp::int32 var_345 = 2;
    wp::float32 var_346;
    wp::float32 var_347;
    const wp::int32 var_348 = 2;
    wp::int32 var_349;
    const wp::int32 var_350 = 0;
    bool var_351;
    wp::float32* var_352;
    wp::float32 var_353;
    const wp::int32 var_354 = 2;
    wp::float32 var_355;
    wp::float32* var_356;
    wp::float32 var_357;
    const wp::int32 var_358 = 2;
    wp::float32 var_359;
    wp::float32 var_360;
    wp::float32* var_361;
    wp::float32 var_362;
    const wp::int32 var_363 = 2;
    wp::float32 var_364;
    wp::float32 var_365;
    const wp::int32 var_366 = 0;
    wp::float32 var_367;
    wp::float32 var_368;
    wp::quat_t<wp::float32> var_369;
    wp::vec_t<3, wp::float32> var_370;
    wp::float32 var_371;
    wp::float32 var_372;
    wp::quat_t<wp::float32> var_373;
    //---------
    // forward
    // def _spring_damper_dof_passive(                                                        <L 86>
    // worldid, jntid = wp.tid()                                                              <L 112>
    builtin_tid2d(var_0, var_1);
    // dofid = jnt_dofadr[jntid]                                                              <L 113>
    var_2 = wp::address(var_jnt_dofadr, var_1);
    var_5 = wp::load(var_2, var_jnt_dofadr, var_4);
    var_3 = wp::copy(var_5);
    // jnttype = jnt_type[jntid]                                                              <L 114>
    var_6 = wp::address(var_jnt_type, var_1);
    var_9 = wp::load(var_6, var_jnt_type, var_8);
    var_7 = wp::copy(var_9);
    // stiffness = jnt_stiffness[worldid % jnt_stiffness.shape[0], jntid]                     <L 115>
    var_10 = &(var_jnt_stiffness.shape);
    var_13 = wp::load(var_10);
    var_12 = wp::extract(var_13, var_11);
    var_14 = wp::mod(var_0, var_12);
    var_15 = wp::address(var_jnt_stiffness, var_14, var_1);
    var_18 = wp::load(var_15, var_jnt_stiffness, var_17);
    var_16 = wp::copy(var_18);
    // spoly = jnt_stiffnesspoly[worldid % jnt_stiffnesspoly.shape[0], jntid]                 <L 116>
    var_19 = &(var_jnt_stiffnesspoly.shape);
    var_22 = wp::load(var_19);
    var_21 = wp::extract(var_22, var_20);
    var_23 = wp::mod(var_0, var_21);
    var_24 = wp::address(var_jnt_stiffnesspoly, var_23, var_1);
    var_27 = wp::load(var_24, var_jnt_stiffnesspoly, var_26);
    var_25 = wp::copy(var_27);
    // has_stiffness = (stiffness != 0.0 or spoly[0] != 0.0 or spoly[1] != 0.0) and not (opt_disableflags & DisableBit.SPRING)       <L 117>
    var_31 = (var_16 != var_30);
    var_29 = var_31;
    if (!var_29) {
        var_33 = wp::extract(var_25, var_32);
        var_35 = (var_33 != var_34);
        var_29 = var_29 || var_35;
    }
    if (!var_29) {
        var_37 = wp::extract(var_25, var_36);
        var_39 = (var_37 != var_38);
        var_29 = var_29 || var_39;
    }
    var_28 = var_29;
    if (var_28) {
        var_41 = wp::bit_and(var_opt_disableflags, var_40);
        var_42 = wp::unot(var_41);
        var_28 = var_28 && var_42;
    }
    // ndof = 1                                                                               <L 119>
    // if jnttype == JointType.FREE:                                                          <L 120>
    var_45 = (var_7 == var_44);
    if (var_45) {
        // ndof = 6                                                                           <L 121>
    }
    else {
        // elif jnttype == JointType.BALL:                                                    <L 122>
        var_48 = (var_7 == var_47);
        if (var_48) {
            // ndof = 3                                                                       <L 123>
        }
        var_50 = wp::where(var_48, var_49, var_43);
    }
    var_51 = wp::where(var_45, var_46, var_50);
    // if opt_disableflags & DisableBit.DAMPER:                                               <L 124>
    var_53 = wp::bit_and(var_opt_disableflags, var_52);
    if (var_53) {
        // for i in range(ndof):                                                              <L 125>
        var_54 = wp::range(var_51);
        start_for_0:;
            if (iter_cmp(var_54) == 0) goto end_for_0;
            var_55 = wp::iter_next(var_54);
            // qfrc_damper_out[worldid, dofid + i] = 0.0                                      <L 126>
            var_57 = wp::add(var_3, var_55);
            wp::array_store(var_qfrc_damper_out, var_0, var_57, var_56);
            goto start_for_0;
        end_for_0:;
    }
    else {
        // dof_damping_id = worldid % dof_damping.shape[0]                                    <L 128>
        var_58 = &(var_dof_damping.shape);
        var_61 = wp::load(var_58);
        var_60 = wp::extract(var_61, var_59);
        var_62 = wp::mod(var_0, var_60);
        // dof_dampingpoly_id = worldid % dof_dampingpoly.shape[0]                            <L 129>
        var_63 = &(var_dof_dampingpoly.shape);
        var_66 = wp::load(var_63);
        var_65 = wp::extract(var_66, var_64);
        var_67 = wp::mod(var_0, var_65);
        // act_damping, act_dpoly = util_misc.actuator_target_damping(                        <L 130>
        // actuator_trntype,                                                                  <L 131>
        // actuator_trnid,                                                                    <L 132>
        // actuator_damping,                                                                  <L 133>
        // actuator_dampingpoly,                                                              <L 134>
        // actuator_gear,                                                                     <L 135>
        // worldid,                                                                           <L 136>
        // ObjType.JOINT,                                                                     <L 137>
        // jntid,                                                                             <L 138>
        // jnt_actuatorid[jntid],                                                             <L 139>
        var_70 = wp::address(var_jnt_actuatorid, var_1);
        var_74 = wp::load(var_70, var_jnt_actuatorid, var_73);
        actuator_target_damping_0(var_actuator_trntype, var_actuator_trnid, var_actuator_damping, var_actuator_dampingpoly, var_actuator_gear, var_0, var_69, var_1, var_74, var_71, var_72);
        // for i in range(ndof):                                                              <L 141>
        var_75 = wp::range(var_51);
        start_for_2:;
            if (iter_cmp(var_75) == 0) goto end_for_2;
            var_76 = wp::iter_next(var_75);
            // damping = dof_damping[dof_damping_id, dofid + i] + act_damping                 <L 142>
            var_77 = wp::add(var_3, var_76);
            var_78 = wp::address(var_dof_damping, var_62, var_77);
            var_81 = wp::load(var_78, var_dof_damping, var_80);
            var_79 = wp::add(var_81, var_71);
            // dpoly = dof_dampingpoly[dof_dampingpoly_id, dofid + i] + act_dpoly             <L 143>
            var_82 = wp::add(var_3, var_76);
            var_83 = wp::address(var_dof_dampingpoly, var_67, var_82);
            var_86 = wp::load(var_83, var_dof_dampingpoly, var_85);
            var_84 = wp::add(var_86, var_72);
            // if damping != 0.0 or dpoly[0] != 0.0 or dpoly[1] != 0.0:                       <L 144>
            var_89 = (var_79 != var_88);
            var_87 = var_89;
            if (!var_87) {
                var_91 = wp::extract(var_84, var_90);
                var_93 = (var_91 != var_92);
                var_87 = var_87 || var_93;
            }
            if (!var_87) {
                var_95 = wp::extract(var_84, var_94);
                var_97 = (var_95 != var_96);
                var_87 = var_87 || var_97;
            }
            if (var_87) {
                // v = qvel_in[worldid, dofid + i]                                            <L 145>
                var_98 = wp::add(var_3, var_76);
                var_99 = wp::address(var_qvel_in, var_0, var_98);
                var_102 = wp::load(var_99, var_qvel_in, var_101);
                var_100 = wp::copy(var_102);
                // qfrc_damper_out[worldid, dofid + i] = -v * util_misc._poly_force(damping, dpoly, v, 1)       <L 146>
                var_103 = wp::neg(var_100);
                var_105 = _poly_force_0(var_79, var_84, var_100, var_104);
                var_106 = wp::mul(var_103, var_105);
                var_107 = wp::add(var_3, var_76);
                wp::array_store(var_qfrc_damper_out, var_0, var_107, var_106);
            }
            else {
                // qfrc_damper_out[worldid, dofid + i] = 0.0                                  <L 148>
                var_109 = wp::add(var_3, var_76);
                wp::array_store(var_qfrc_damper_out, var_0, var_109, var_108);
            }
            goto start_for_2;
        end_for_2:;
    }
    var_110 = wp::where(var_53, var_55, var_76);
    // if not has_stiffness:                                                                  <L 150>
    var_111 = wp::unot(var_28);
    if (var_111) {
        // for i in range(ndof):                                                              <L 151>
        var_112 = wp::range(var_51);
        start_for_4:;
            if (iter_cmp(var_112) == 0) goto end_for_4;
            var_113 = wp::iter_next(var_112);
            // qfrc_spring_out[worldid, dofid + i] = 0.0                                      <L 152>
            var_115 = wp::add(var_3, var_113);
            wp::array_store(var_qfrc_spring_out, var_0, var_115, var_114);
            goto start_for_4;
        end_for_4:;
        // return                                                                             <L 153>
        return;
    }
    var_116 = wp::where(var_111, var_113, var_110);
    // qposid = jnt_qposadr[jntid]                                                            <L 154>
    var_117 = wp::address(var_jnt_qposadr, var_1);
    var_120 = wp::load(var_117, var_jnt_qposadr, var_119);
    var_118 = wp::copy(var_120);
    // qpos_spring_id = worldid % qpos_spring.shape[0]                                        <L 155>
    var_121 = &(var_qpos_spring.shape);
    var_124 = wp::load(var_121);
    var_123 = wp::extract(var_124, var_122);
    var_125 = wp::mod(var_0, var_123);
    // padr = jnt_plasticadr[jntid]                                                           <L 156>
    var_126 = wp::address(var_jnt_plasticadr, var_1);
    var_129 = wp::load(var_126, var_jnt_plasticadr, var_128);
    var_127 = wp::copy(var_129);
    // if jnttype == JointType.FREE:                                                          <L 158>
    var_131 = (var_7 == var_130);
    if (var_131) {
        // ref_pos = wp.vec3(                                                                 <L 160>
        // qpos_spring[qpos_spring_id, qposid + 0],                                           <L 161>
        var_133 = wp::add(var_118, var_132);
        var_134 = wp::address(var_qpos_spring, var_125, var_133);
        // qpos_spring[qpos_spring_id, qposid + 1],                                           <L 162>
        var_136 = wp::add(var_118, var_135);
        var_137 = wp::address(var_qpos_spring, var_125, var_136);
        // qpos_spring[qpos_spring_id, qposid + 2],                                           <L 163>
        var_139 = wp::add(var_118, var_138);
        var_140 = wp::address(var_qpos_spring, var_125, var_139);
        var_143 = wp::load(var_134, var_qpos_spring, var_142);
        var_145 = wp::load(var_137, var_qpos_spring, var_144);
        var_147 = wp::load(var_140, var_qpos_spring, var_146);
        var_141 = wp::vec_t<3, wp::float32>(var_143, var_145, var_147);
        // ref = wp.quat(                                                                     <L 165>
        // qpos_spring[qpos_spring_id, qposid + 3],                                           <L 166>
        var_149 = wp::add(var_118, var_148);
        var_150 = wp::address(var_qpos_spring, var_125, var_149);
        // qpos_spring[qpos_spring_id, qposid + 4],                                           <L 167>
        var_152 = wp::add(var_118, var_151);
        var_153 = wp::address(var_qpos_spring, var_125, var_152);
        // qpos_spring[qpos_spring_id, qposid + 5],                                           <L 168>
        var_155 = wp::add(var_118, var_154);
        var_156 = wp::address(var_qpos_spring, var_125, var_155);
        // qpos_spring[qpos_spring_id, qposid + 6],                                           <L 169>
        var_158 = wp::add(var_118, var_157);
        var_159 = wp::address(var_qpos_spring, var_125, var_158);
        var_162 = wp::load(var_150, var_qpos_spring, var_161);
        var_164 = wp::load(var_153, var_qpos_spring, var_163);
        var_166 = wp::load(var_156, var_qpos_spring, var_165);
        var_168 = wp::load(var_159, var_qpos_spring, var_167);
        var_160 = wp::quat_t<wp::float32>(var_162, var_164, var_166, var_168);
        // dif = wp.vec3(                                                                     <L 171>
        // qpos_in[worldid, qposid + 0] - ref_pos[0],                                         <L 172>
        var_170 = wp::add(var_118, var_169);
        var_171 = wp::address(var_qpos_in, var_0, var_170);
        var_173 = wp::extract(var_141, var_172);
        var_176 = wp::load(var_171, var_qpos_in, var_175);
        var_174 = wp::sub(var_176, var_173);
        // qpos_in[worldid, qposid + 1] - ref_pos[1],                                         <L 173>
        var_178 = wp::add(var_118, var_177);
        var_179 = wp::address(var_qpos_in, var_0, var_178);
        var_181 = wp::extract(var_141, var_180);
        var_184 = wp::load(var_179, var_qpos_in, var_183);
        var_182 = wp::sub(var_184, var_181);
        // qpos_in[worldid, qposid + 2] - ref_pos[2],                                         <L 174>
        var_186 = wp::add(var_118, var_185);
        var_187 = wp::address(var_qpos_in, var_0, var_186);
        var_189 = wp::extract(var_141, var_188);
        var_192 = wp::load(var_187, var_qpos_in, var_191);
        var_190 = wp::sub(var_192, var_189);
        var_193 = wp::vec_t<3, wp::float32>(var_174, var_182, var_190);
        // r = wp.length(dif)                                                                 <L 176>
        var_194 = wp::length(var_193);
        // k = util_misc._poly_force(stiffness, spoly, r, 0)                                  <L 177>
        var_196 = _poly_force_0(var_16, var_25, var_194, var_195);
        // qfrc_spring_out[worldid, dofid + 0] = -k * dif[0]                                  <L 178>
        var_197 = wp::neg(var_196);
        var_199 = wp::extract(var_193, var_198);
        var_200 = wp::mul(var_197, var_199);
        var_202 = wp::add(var_3, var_201);
        wp::array_store(var_qfrc_spring_out, var_0, var_202, var_200);
        // qfrc_spring_out[worldid, dofid + 1] = -k * dif[1]                                  <L 179>
        var_203 = wp::neg(var_196);
        var_205 = wp::extract(var_193, var_204);
        var_206 = wp::mul(var_203, var_205);
        var_208 = wp::add(var_3, var_207);
        wp::array_store(var_qfrc_spring_out, var_0, var_208, var_206);
        // qfrc_spring_out[worldid, dofid + 2] = -k * dif[2]                                  <L 180>
        var_209 = wp::neg(var_196);
        var_211 = wp::extract(var_193, var_210);
        var_212 = wp::mul(var_209, var_211);
        var_214 = wp::add(var_3, var_213);
        wp::array_store(var_qfrc_spring_out, var_0, var_214, var_212);
        // rot = wp.quat(                                                                     <L 182>
        // qpos_in[worldid, qposid + 3],                                                      <L 183>
        var_216 = wp::add(var_118, var_215);
        var_217 = wp::address(var_qpos_in, var_0, var_216);
        // qpos_in[worldid, qposid + 4],                                                      <L 184>
        var_219 = wp::add(var_118, var_218);
        var_220 = wp::address(var_qpos_in, var_0, var_219);
        // qpos_in[worldid, qposid + 5],                                                      <L 185>
        var_222 = wp::add(var_118, var_221);
        var_223 = wp::address(var_qpos_in, var_0, var_222);
        // qpos_in[worldid, qposid + 6],                                                      <L 186>
        var_225 = wp::add(var_118, var_224);
        var_226 = wp::address(var_qpos_in, var_0, var_225);
        var_229 = wp::load(var_217, var_qpos_in, var_228);
        var_231 = wp::load(var_220, var_qpos_in, var_230);
        var_233 = wp::load(var_223, var_qpos_in, var_232);
        var_235 = wp::load(var_226, var_qpos_in, var_234);
        var_227 = wp::quat_t<wp::float32>(var_229, var_231, var_233, var_235);
        // rot = wp.normalize(rot)                                                            <L 188>
        var_236 = wp::normalize(var_227);
        // dif = math.quat_sub(rot, ref)                                                      <L 189>
        var_237 = quat_sub_0(var_236, var_160);
        // r_rot = wp.length(dif)                                                             <L 190>
        var_238 = wp::length(var_237);
        // k_rot = util_misc._poly_force(stiffness, spoly, r_rot, 0)                          <L 191>
        var_240 = _poly_force_0(var_16, var_25, var_238, var_239);
        // qfrc_spring_out[worldid, dofid + 3] = -k_rot * dif[0]                              <L 192>
        var_241 = wp::neg(var_240);
        var_243 = wp::extract(var_237, var_242);
        var_244 = wp::mul(var_241, var_243);
        var_246 = wp::add(var_3, var_245);
        wp::array_store(var_qfrc_spring_out, var_0, var_246, var_244);
        // qfrc_spring_out[worldid, dofid + 4] = -k_rot * dif[1]                              <L 193>
        var_247 = wp::neg(var_240);
        var_249 = wp::extract(var_237, var_248);
        var_250 = wp::mul(var_247, var_249);
        var_252 = wp::add(var_3, var_251);
        wp::array_store(var_qfrc_spring_out, var_0, var_252, var_250);
        // qfrc_spring_out[worldid, dofid + 5] = -k_rot * dif[2]                              <L 194>
        var_253 = wp::neg(var_240);
        var_255 = wp::extract(var_237, var_254);
        var_256 = wp::mul(var_253, var_255);
        var_258 = wp::add(var_3, var_257);
        wp::array_store(var_qfrc_spring_out, var_0, var_258, var_256);
    }
    else {
        // elif jnttype == JointType.BALL:                                                    <L 196>
        var_260 = (var_7 == var_259);
        if (var_260) {
            // rot = wp.quat(                                                                 <L 198>
            // qpos_in[worldid, qposid + 0],                                                  <L 199>
            var_262 = wp::add(var_118, var_261);
            var_263 = wp::address(var_qpos_in, var_0, var_262);
            // qpos_in[worldid, qposid + 1],                                                  <L 200>
            var_265 = wp::add(var_118, var_264);
            var_266 = wp::address(var_qpos_in, var_0, var_265);
            // qpos_in[worldid, qposid + 2],                                                  <L 201>
            var_268 = wp::add(var_118, var_267);
            var_269 = wp::address(var_qpos_in, var_0, var_268);
            // qpos_in[worldid, qposid + 3],                                                  <L 202>
            var_271 = wp::add(var_118, var_270);
            var_272 = wp::address(var_qpos_in, var_0, var_271);
            var_275 = wp::load(var_263, var_qpos_in, var_274);
            var_277 = wp::load(var_266, var_qpos_in, var_276);
            var_279 = wp::load(var_269, var_qpos_in, var_278);
            var_281 = wp::load(var_272, var_qpos_in, var_280);
            var_273 = wp::quat_t<wp::float32>(var_275, var_277, var_279, var_281);
            // rot = wp.normalize(rot)                                                        <L 204>
            var_282 = wp::normalize(var_273);
            // if padr >= 0:                                                                  <L 205>
            var_284 = (var_127 >= var_283);
            if (var_284) {
                // ref = wp.quat(                                                             <L 206>
                // plastic_in[worldid, padr + 0],                                             <L 207>
                var_286 = wp::add(var_127, var_285);
                var_287 = wp::address(var_plastic_in, var_0, var_286);
                // plastic_in[worldid, padr + 1],                                             <L 208>
                var_289 = wp::add(var_127, var_288);
                var_290 = wp::address(var_plastic_in, var_0, var_289);
                // plastic_in[worldid, padr + 2],                                             <L 209>
                var_292 = wp::add(var_127, var_291);
                var_293 = wp::address(var_plastic_in, var_0, var_292);
                // plastic_in[worldid, padr + 3],                                             <L 210>
                var_295 = wp::add(var_127, var_294);
                var_296 = wp::address(var_plastic_in, var_0, var_295);
                var_299 = wp::load(var_287, var_plastic_in, var_298);
                var_301 = wp::load(var_290, var_plastic_in, var_300);
                var_303 = wp::load(var_293, var_plastic_in, var_302);
                var_305 = wp::load(var_296, var_plastic_in, var_304);
                var_297 = wp::quat_t<wp::float32>(var_299, var_301, var_303, var_305);
            }
            else {
                // ref = wp.quat(                                                             <L 213>
                // qpos_spring[qpos_spring_id, qposid + 0],                                   <L 214>
                var_307 = wp::add(var_118, var_306);
                var_308 = wp::address(var_qpos_spring, var_125, var_307);
                // qpos_spring[qpos_spring_id, qposid + 1],                                   <L 215>
                var_310 = wp::add(var_118, var_309);
                var_311 = wp::address(var_qpos_spring, var_125, var_310);
                // qpos_spring[qpos_spring_id, qposid + 2],                                   <L 216>
                var_313 = wp::add(var_118, var_312);
                var_314 = wp::address(var_qpos_spring, var_125, var_313);
                // qpos_spring[qpos_spring_id, qposid + 3],                                   <L 217>
                var_316 = wp::add(var_118, var_315);
                var_317 = wp::address(var_qpos_spring, var_125, var_316);
                var_320 = wp::load(var_308, var_qpos_spring, var_319);
                var_322 = wp::load(var_311, var_qpos_spring, var_321);
                var_324 = wp::load(var_314, var_qpos_spring, var_323);
                var_326 = wp::load(var_317, var_qpos_spring, var_325);
                var_318 = wp::quat_t<wp::float32>(var_320, var_322, var_324, var_326);
            }
            var_327 = wp::where(var_284, var_297, var_318);
            // dif = math.quat_sub(rot, ref)                                                  <L 219>
            var_328 = quat_sub_0(var_282, var_327);
            // r = wp.length(dif)                                                             <L 220>
            var_329 = wp::length(var_328);
            // k = util_misc._poly_force(stiffness, spoly, r, 0)                              <L 221>
            var_331 = _poly_force_0(var_16, var_25, var_329, var_330);
            // qfrc_spring_out[worldid, dofid + 0] = -k * dif[0]                              <L 222>
            var_332 = wp::neg(var_331);
            var_334 = wp::extract(var_328, var_333);
            var_335 = wp::mul(var_332, var_334);
            var_337 = wp::add(var_3, var_336);
            wp::array_store(var_qfrc_spring_out, var_0, var_337, var_335);
            // qfrc_spring_out[worldid, dofid + 1] = -k * dif[1]                              <L 223>
            var_338 = wp::neg(var_331);
            var_340 = wp::extract(var_328, var_339);
            var_341 = wp::mul(var_338, var_340);
            var_343 = wp::add(var_3, var_342);
            wp::array_store(var_qfrc_spring_out, var_0, var_343, var_341);
            // qfrc_spring_out[worldid, dofid + 2] = -k * dif[2]                              <L 224>
            var_344 = wp::neg(var_331);
            var_346 = wp::extract(var_328, var_345);
            var_347 = wp::mul(var_344, var_346);
            var_349 = wp::add(var_3, var_348);
            wp::array_store(var_qfrc_spring_out, var_0, var_349, var_347);
        }
        else {
            // ref_scalar = plastic_in[worldid, padr] if padr >= 0 else qpos_spring[qpos_spring_id, qposid]       <L 228>
            var_351 = (var_127 >= var_350);
            if (var_351) {
                var_352 = wp::address(var_plastic_in, var_0, var_127);
                var_355 = wp::load(var_352, var_plastic_in, var_354);
                var_353 = wp::copy(var_355);
            }
            else {
                var_356 = wp::address(var_qpos_spring, var_125, var_118);
                var_359 = wp::load(var_356, var_qpos_spring, var_358);
                var_357 = wp::copy(var_359);
            }
            var_360 = wp::where(var_351, var_353, var_357);
            // fdif = qpos_in[worldid, qposid] - ref_scalar                                   <L 229>
            var_361 = wp::address(var_qpos_in, var_0, var_118);
            var_364 = wp::load(var_361, var_qpos_in, var_363);
            var_362 = wp::sub(var_364, var_360);
            // qfrc_spring_out[worldid, dofid] = -fdif * util_misc._poly_force(stiffness, spoly, fdif, 0)       <L 230>
            var_365 = wp::neg(var_362);
            var_367 = _poly_force_0(var_16, var_25, var_362, var_366);
            var_368 = wp::mul(var_365, var_367);
            wp::array_store(var_qfrc_spring_out, var_0, var_3, var_368);
        }
    }
    var_369 = wp::where(var_131, var_160, var_327);
    var_370 = wp::where(var_131, var_237, var_328);
    var_371 = wp::where(var_131, var_194, var_329);
    var_372 = wp::where(var_131, var_196, var_331);
    var_373 = wp::where(var_131, var_236, var_282);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _spring_damper_dof_passive_c50a4c3d_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__spring_damper_dof_passive_c50a4c3d *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _spring_damper_dof_passive_c50a4c3d_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _spring_damper_dof_passive_c50a4c3d_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _spring_damper_dof_passive_c50a4c3d_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__spring_damper_dof_passive_c50a4c3d *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _spring_damper_dof_passive_c50a4c3d_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _spring_damper_dof_passive_c50a4c3d_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__spring_damper_dof_passive_c50a4c3d *_wp_args)
{
    _spring_damper_dof_passive_c50a4c3d_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__eval_rod_chains_f6ed0c28 {
    wp::array_t<wp::float32> qpos0;
    wp::array_t<wp::int32> jnt_qposadr;
    wp::array_t<wp::int32> flex_vertadr;
    wp::array_t<wp::int32> flex_bendingadr;
    wp::array_t<wp::int32> flex_plasticadr;
    wp::array_t<wp::int32> flex_vertbodyid;
    wp::array_t<wp::float32> flex_bending;
    wp::array_t<bool> flex_rod_is_chain;
    wp::array_t<bool> flex_rod_root_clamped;
    wp::array_t<bool> flex_rod_tail_clamped;
    wp::array_t<wp::int32> flex_rod_hingeadr;
    wp::array_t<wp::int32> flex_rod_edgeadr;
    wp::array_t<wp::int32> flex_rod_edgenum;
    wp::array_t<wp::vec_t<2, wp::int32>> flex_rodedge_vert;
    wp::array_t<wp::int32> flex_rodedge_jnt;
    wp::array_t<wp::float32> qpos_in;
    wp::array_t<wp::float32> plastic_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flexvert_xpos_in;
    wp::array_t<bool> flex_rod_chain_valid_in;
    wp::array_t<bool> flex_rod_ref_ok_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rod_frame0_loc_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rod_frame0_ref_in;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rod_tail_loc_in;
    wp::array_t<wp::vec_t<2, wp::float32>> flex_rodhinge_om0_in;
    wp::array_t<bool> flex_rod_chain_ok_out;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rodhinge_g_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> flex_rodhinge_Wk_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> flex_rodhinge_Wd_out;
    wp::array_t<wp::float32> flex_rodedge_ktheta_out;
    wp::array_t<wp::float32> flex_rodedge_grad_out;
    wp::array_t<wp::vec_t<3, wp::float32>> flex_rodedge_frc_out;
    wp::array_t<wp::vec_t<6, wp::float32>> flex_rod_end_torque_out;
    wp::array_t<bool> flex_rod_chain_valid_out;
};


template <bool wp_linear_contiguous>
static void _eval_rod_chains_f6ed0c28_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__eval_rod_chains_f6ed0c28 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_qpos0 = _wp_args->qpos0;
    wp::array_t<wp::int32> var_jnt_qposadr = _wp_args->jnt_qposadr;
    wp::array_t<wp::int32> var_flex_vertadr = _wp_args->flex_vertadr;
    wp::array_t<wp::int32> var_flex_bendingadr = _wp_args->flex_bendingadr;
    wp::array_t<wp::int32> var_flex_plasticadr = _wp_args->flex_plasticadr;
    wp::array_t<wp::int32> var_flex_vertbodyid = _wp_args->flex_vertbodyid;
    wp::array_t<wp::float32> var_flex_bending = _wp_args->flex_bending;
    wp::array_t<bool> var_flex_rod_is_chain = _wp_args->flex_rod_is_chain;
    wp::array_t<bool> var_flex_rod_root_clamped = _wp_args->flex_rod_root_clamped;
    wp::array_t<bool> var_flex_rod_tail_clamped = _wp_args->flex_rod_tail_clamped;
    wp::array_t<wp::int32> var_flex_rod_hingeadr = _wp_args->flex_rod_hingeadr;
    wp::array_t<wp::int32> var_flex_rod_edgeadr = _wp_args->flex_rod_edgeadr;
    wp::array_t<wp::int32> var_flex_rod_edgenum = _wp_args->flex_rod_edgenum;
    wp::array_t<wp::vec_t<2, wp::int32>> var_flex_rodedge_vert = _wp_args->flex_rodedge_vert;
    wp::array_t<wp::int32> var_flex_rodedge_jnt = _wp_args->flex_rodedge_jnt;
    wp::array_t<wp::float32> var_qpos_in = _wp_args->qpos_in;
    wp::array_t<wp::float32> var_plastic_in = _wp_args->plastic_in;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_xmat_in = _wp_args->xmat_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flexvert_xpos_in = _wp_args->flexvert_xpos_in;
    wp::array_t<bool> var_flex_rod_chain_valid_in = _wp_args->flex_rod_chain_valid_in;
    wp::array_t<bool> var_flex_rod_ref_ok_in = _wp_args->flex_rod_ref_ok_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_loc_in = _wp_args->flex_rod_frame0_loc_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_frame0_ref_in = _wp_args->flex_rod_frame0_ref_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rod_tail_loc_in = _wp_args->flex_rod_tail_loc_in;
    wp::array_t<wp::vec_t<2, wp::float32>> var_flex_rodhinge_om0_in = _wp_args->flex_rodhinge_om0_in;
    wp::array_t<bool> var_flex_rod_chain_ok_out = _wp_args->flex_rod_chain_ok_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rodhinge_g_out = _wp_args->flex_rodhinge_g_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_flex_rodhinge_Wk_out = _wp_args->flex_rodhinge_Wk_out;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_flex_rodhinge_Wd_out = _wp_args->flex_rodhinge_Wd_out;
    wp::array_t<wp::float32> var_flex_rodedge_ktheta_out = _wp_args->flex_rodedge_ktheta_out;
    wp::array_t<wp::float32> var_flex_rodedge_grad_out = _wp_args->flex_rodedge_grad_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_flex_rodedge_frc_out = _wp_args->flex_rodedge_frc_out;
    wp::array_t<wp::vec_t<6, wp::float32>> var_flex_rod_end_torque_out = _wp_args->flex_rod_end_torque_out;
    wp::array_t<bool> var_flex_rod_chain_valid_out = _wp_args->flex_rod_chain_valid_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    bool* var_2;
    const wp::int32 var_3 = 2;
    bool var_4;
    const wp::int32 var_5 = 2;
    bool var_6;
    const bool var_7 = true;
    const wp::float32 var_8 = 0.0;
    wp::vec_t<3, wp::float32> var_9;
    const bool var_10 = false;
    wp::vec_t<6, wp::float32> var_11;
    bool var_12;
    const bool var_13 = false;
    bool* var_14;
    bool var_15;
    const wp::int32 var_16 = 1;
    bool var_17;
    bool* var_18;
    bool var_19;
    const wp::int32 var_20 = 2;
    bool var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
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
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    bool var_40;
    const wp::int32 var_41 = 0;
    bool var_42;
    const wp::int32 var_43 = 0;
    bool var_44;
    const wp::int32 var_45 = 0;
    bool var_46;
    const wp::int32 var_47 = 0;
    bool var_48;
    wp::int32* var_49;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::int32* var_53;
    wp::int32 var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    bool* var_57;
    bool var_58;
    const wp::int32 var_59 = 1;
    bool var_60;
    bool* var_61;
    bool var_62;
    const wp::int32 var_63 = 1;
    bool var_64;
    const wp::int32 var_65 = 0;
    bool var_66;
    bool var_67;
    wp::vec_t<3, wp::float32> var_68;
    wp::vec_t<3, wp::float32> var_69;
    wp::vec_t<3, wp::float32> var_70;
    wp::vec_t<3, wp::float32> var_71;
    wp::float32 var_72;
    bool var_73;
    const bool var_74 = false;
    bool var_75;
    wp::range_t var_76;
    wp::int32 var_77;
    const wp::int32 var_78 = 1;
    wp::int32 var_79;
    bool var_80;
    bool var_81;
    wp::vec_t<3, wp::float32> var_82;
    wp::vec_t<3, wp::float32> var_83;
    wp::vec_t<3, wp::float32> var_84;
    wp::vec_t<3, wp::float32> var_85;
    wp::float32 var_86;
    bool var_87;
    bool var_88;
    wp::vec_t<3, wp::float32> var_89;
    wp::vec_t<3, wp::float32> var_90;
    bool var_91;
    const wp::int32 var_92 = 1;
    wp::int32 var_93;
    const wp::int32 var_94 = 10;
    wp::int32 var_95;
    wp::int32 var_96;
    const wp::int32 var_97 = 0;
    wp::int32 var_98;
    wp::float32* var_99;
    wp::int32 var_100;
    const wp::int32 var_101 = 1;
    wp::float32 var_102;
    wp::int32 var_103;
    const wp::int32 var_104 = 1;
    wp::int32 var_105;
    wp::float32* var_106;
    wp::int32 var_107;
    const wp::int32 var_108 = 1;
    wp::float32 var_109;
    wp::int32 var_110;
    const wp::int32 var_111 = 2;
    wp::int32 var_112;
    wp::float32* var_113;
    wp::int32 var_114;
    const wp::int32 var_115 = 1;
    wp::float32 var_116;
    wp::int32 var_117;
    wp::vec_t<3, wp::float32>* var_118;
    wp::vec_t<3, wp::float32>* var_119;
    wp::vec_t<3, wp::float32>* var_120;
    bool var_121;
    wp::vec_t<3, wp::float32> var_122;
    wp::mat_t<3, 3, wp::float32> var_123;
    wp::mat_t<3, 3, wp::float32> var_124;
    const wp::int32 var_125 = 2;
    wp::vec_t<3, wp::float32> var_126;
    const wp::int32 var_127 = 2;
    wp::vec_t<3, wp::float32> var_128;
    const wp::int32 var_129 = 2;
    wp::vec_t<3, wp::float32> var_130;
    bool var_131;
    bool var_132;
    const wp::int32 var_133 = 5;
    wp::int32 var_134;
    wp::float32* var_135;
    const wp::float32 var_136 = 0.0;
    bool var_137;
    const wp::int32 var_138 = 1;
    wp::float32 var_139;
    const wp::int32 var_140 = 6;
    wp::int32 var_141;
    wp::float32* var_142;
    const wp::float32 var_143 = 0.0;
    bool var_144;
    const wp::int32 var_145 = 1;
    wp::float32 var_146;
    const wp::int32 var_147 = 9;
    wp::int32 var_148;
    wp::float32* var_149;
    const wp::float32 var_150 = 0.0;
    bool var_151;
    const wp::int32 var_152 = 1;
    wp::float32 var_153;
    const bool var_154 = true;
    bool var_155;
    bool var_156;
    wp::vec_t<3, wp::float32> var_157;
    wp::vec_t<3, wp::float32> var_158;
    wp::shape_t* var_159;
    const wp::int32 var_160 = 0;
    wp::int32 var_161;
    wp::shape_t var_162;
    wp::int32 var_163;
    const wp::int32 var_164 = 0;
    bool var_165;
    bool var_166;
    wp::vec_t<3, wp::float32> var_167;
    wp::vec_t<3, wp::float32> var_168;
    wp::vec_t<3, wp::float32> var_169;
    wp::vec_t<3, wp::float32> var_170;
    wp::float32 var_171;
    const wp::int32 var_172 = 0;
    wp::int32 var_173;
    wp::int32* var_174;
    wp::int32 var_175;
    const wp::int32 var_176 = 1;
    wp::int32 var_177;
    const wp::int32 var_178 = 0;
    bool var_179;
    wp::int32* var_180;
    const wp::int32 var_181 = 1;
    wp::int32 var_182;
    wp::float32* var_183;
    wp::int32* var_184;
    const wp::int32 var_185 = 1;
    wp::int32 var_186;
    wp::float32* var_187;
    wp::float32 var_188;
    const wp::int32 var_189 = 2;
    wp::float32 var_190;
    const wp::int32 var_191 = 2;
    wp::float32 var_192;
    const wp::float32 var_193 = 0.0;
    wp::float32 var_194;
    const wp::float32 var_195 = 0.0;
    wp::float32 var_196;
    const wp::float32 var_197 = 0.0;
    wp::float32 var_198;
    wp::vec_t<3, wp::float32> var_199;
    wp::vec_t<3, wp::float32> var_200;
    wp::vec_t<3, wp::float32> var_201;
    wp::range_t var_202;
    wp::int32 var_203;
    const wp::int32 var_204 = 1;
    wp::int32 var_205;
    bool var_206;
    bool var_207;
    wp::vec_t<3, wp::float32> var_208;
    wp::vec_t<3, wp::float32> var_209;
    wp::vec_t<3, wp::float32> var_210;
    wp::vec_t<3, wp::float32> var_211;
    wp::float32 var_212;
    wp::int32 var_213;
    wp::int32* var_214;
    wp::int32 var_215;
    const wp::int32 var_216 = 1;
    wp::int32 var_217;
    const wp::int32 var_218 = 0;
    bool var_219;
    wp::int32* var_220;
    const wp::int32 var_221 = 1;
    wp::int32 var_222;
    wp::float32* var_223;
    wp::int32* var_224;
    const wp::int32 var_225 = 1;
    wp::int32 var_226;
    wp::float32* var_227;
    wp::float32 var_228;
    const wp::int32 var_229 = 2;
    wp::float32 var_230;
    const wp::int32 var_231 = 2;
    wp::float32 var_232;
    const wp::float32 var_233 = 0.0;
    wp::float32 var_234;
    const wp::float32 var_235 = 0.0;
    wp::float32 var_236;
    const wp::float32 var_237 = 0.0;
    wp::float32 var_238;
    wp::vec_t<3, wp::float32> var_239;
    bool var_240;
    wp::vec_t<3, wp::float32> var_241;
    wp::vec_t<3, wp::float32> var_242;
    wp::float32 var_243;
    wp::float32 var_244;
    wp::float32 var_245;
    bool var_246;
    const wp::int32 var_247 = 0;
    bool var_248;
    const wp::int32 var_249 = 6;
    wp::int32 var_250;
    wp::int32 var_251;
    wp::int32 var_252;
    wp::float32* var_253;
    wp::float32 var_254;
    const wp::int32 var_255 = 2;
    wp::float32 var_256;
    wp::float32 var_257;
    const wp::float32 var_258 = 2.0;
    const wp::float32 var_259 = 3.141592653589793;
    wp::float32 var_260;
    const wp::float32 var_261 = 2.0;
    const wp::float32 var_262 = 3.141592653589793;
    wp::float32 var_263;
    wp::float32 var_264;
    wp::float32 var_265;
    wp::float32 var_266;
    wp::float32 var_267;
    wp::float32 var_268;
    const wp::int32 var_269 = 1;
    wp::int32 var_270;
    wp::int32 var_271;
    wp::int32 var_272;
    const wp::int32 var_273 = 0;
    wp::int32 var_274;
    wp::float32* var_275;
    wp::int32 var_276;
    const wp::int32 var_277 = 1;
    wp::float32 var_278;
    wp::int32 var_279;
    const wp::int32 var_280 = 1;
    wp::int32 var_281;
    wp::float32* var_282;
    wp::int32 var_283;
    const wp::int32 var_284 = 1;
    wp::float32 var_285;
    wp::int32 var_286;
    const wp::int32 var_287 = 2;
    wp::int32 var_288;
    wp::float32* var_289;
    wp::int32 var_290;
    const wp::int32 var_291 = 1;
    wp::float32 var_292;
    wp::int32 var_293;
    wp::vec_t<3, wp::float32>* var_294;
    wp::vec_t<3, wp::float32>* var_295;
    wp::vec_t<3, wp::float32>* var_296;
    bool var_297;
    wp::vec_t<3, wp::float32> var_298;
    wp::mat_t<3, 3, wp::float32> var_299;
    wp::mat_t<3, 3, wp::float32> var_300;
    const wp::int32 var_301 = 2;
    wp::vec_t<3, wp::float32> var_302;
    const wp::int32 var_303 = 2;
    wp::vec_t<3, wp::float32> var_304;
    const wp::int32 var_305 = 2;
    wp::vec_t<3, wp::float32> var_306;
    const wp::int32 var_307 = 4;
    wp::int32 var_308;
    wp::float32* var_309;
    wp::float32 var_310;
    const wp::int32 var_311 = 1;
    wp::float32 var_312;
    const wp::int32 var_313 = 5;
    wp::int32 var_314;
    wp::float32* var_315;
    wp::float32 var_316;
    const wp::int32 var_317 = 1;
    wp::float32 var_318;
    const wp::int32 var_319 = 8;
    wp::int32 var_320;
    wp::float32* var_321;
    wp::float32 var_322;
    const wp::int32 var_323 = 1;
    wp::float32 var_324;
    wp::float32 var_325;
    wp::float32 var_326;
    wp::int32 var_327;
    wp::vec_t<2, wp::float32>* var_328;
    wp::vec_t<2, wp::float32> var_329;
    const wp::int32 var_330 = 2;
    wp::vec_t<2, wp::float32> var_331;
    const wp::int32 var_332 = 0;
    wp::float32 var_333;
    const wp::int32 var_334 = 1;
    wp::float32 var_335;
    wp::float32 var_336;
    wp::float32 var_337;
    wp::vec_t<3, wp::float32> var_338;
    wp::vec_t<3, wp::float32> var_339;
    wp::vec_t<3, wp::float32> var_340;
    wp::float32 var_341;
    wp::vec_t<3, wp::float32> var_342;
    wp::vec_t<3, wp::float32> var_343;
    wp::vec_t<3, wp::float32> var_344;
    wp::float32 var_345;
    wp::float32 var_346;
    wp::float32 var_347;
    wp::float32 var_348;
    wp::float32 var_349;
    wp::float32 var_350;
    wp::float32 var_351;
    wp::float32 var_352;
    wp::float32 var_353;
    wp::float32 var_354;
    wp::float32 var_355;
    wp::float32 var_356;
    wp::float32 var_357;
    wp::float32 var_358;
    wp::float32 var_359;
    wp::float32 var_360;
    wp::float32 var_361;
    bool var_362;
    const wp::float32 var_363 = 0.0;
    wp::float32 var_364;
    wp::float32 var_365;
    wp::float32 var_366;
    wp::float32 var_367;
    wp::float32 var_368;
    wp::float32 var_369;
    wp::float32 var_370;
    wp::float32 var_371;
    wp::float32 var_372;
    wp::float32 var_373;
    wp::float32 var_374;
    wp::float32 var_375;
    wp::float32 var_376;
    wp::float32 var_377;
    wp::vec_t<3, wp::float32> var_378;
    wp::vec_t<3, wp::float32> var_379;
    wp::vec_t<3, wp::float32> var_380;
    wp::float32 var_381;
    wp::vec_t<3, wp::float32> var_382;
    wp::vec_t<3, wp::float32> var_383;
    wp::vec_t<3, wp::float32> var_384;
    wp::float32 var_385;
    wp::float32 var_386;
    wp::float32 var_387;
    wp::float32 var_388;
    wp::float32 var_389;
    wp::float32 var_390;
    wp::float32 var_391;
    wp::float32 var_392;
    wp::float32 var_393;
    wp::float32 var_394;
    wp::float32 var_395;
    wp::float32 var_396;
    wp::float32 var_397;
    wp::float32 var_398;
    wp::float32 var_399;
    wp::float32 var_400;
    wp::float32 var_401;
    bool var_402;
    const wp::float32 var_403 = 0.0;
    wp::float32 var_404;
    wp::float32 var_405;
    wp::float32 var_406;
    wp::float32 var_407;
    wp::float32 var_408;
    wp::float32 var_409;
    wp::float32 var_410;
    wp::float32 var_411;
    wp::float32 var_412;
    wp::float32 var_413;
    wp::float32 var_414;
    wp::float32 var_415;
    wp::float32 var_416;
    wp::float32 var_417;
    const wp::float32 var_418 = 2.0;
    wp::float32 var_419;
    wp::float32 var_420;
    wp::float32 var_421;
    wp::float32 var_422;
    const wp::float32 var_423 = 2.0;
    wp::float32 var_424;
    wp::float32 var_425;
    wp::vec_t<3, wp::float32> var_426;
    wp::vec_t<3, wp::float32> var_427;
    const wp::float32 var_428 = 2.0;
    wp::float32 var_429;
    wp::float32 var_430;
    wp::vec_t<3, wp::float32> var_431;
    wp::vec_t<3, wp::float32> var_432;
    wp::float32 var_433;
    wp::vec_t<3, wp::float32> var_434;
    wp::float32 var_435;
    wp::vec_t<3, wp::float32> var_436;
    wp::vec_t<3, wp::float32> var_437;
    wp::float32 var_438;
    wp::vec_t<3, wp::float32> var_439;
    wp::vec_t<3, wp::float32> var_440;
    wp::float32 var_441;
    wp::vec_t<3, wp::float32> var_442;
    wp::vec_t<3, wp::float32> var_443;
    wp::mat_t<3, 3, wp::float32> var_444;
    wp::mat_t<3, 3, wp::float32> var_445;
    wp::mat_t<3, 3, wp::float32> var_446;
    wp::mat_t<3, 3, wp::float32> var_447;
    wp::mat_t<3, 3, wp::float32> var_448;
    wp::mat_t<3, 3, wp::float32> var_449;
    wp::mat_t<3, 3, wp::float32> var_450;
    wp::mat_t<3, 3, wp::float32> var_451;
    wp::mat_t<3, 3, wp::float32> var_452;
    wp::mat_t<3, 3, wp::float32> var_453;
    wp::mat_t<3, 3, wp::float32> var_454;
    wp::mat_t<3, 3, wp::float32> var_455;
    wp::mat_t<3, 3, wp::float32> var_456;
    wp::mat_t<3, 3, wp::float32> var_457;
    wp::mat_t<3, 3, wp::float32> var_458;
    wp::mat_t<3, 3, wp::float32> var_459;
    wp::mat_t<3, 3, wp::float32> var_460;
    wp::mat_t<3, 3, wp::float32> var_461;
    wp::float32 var_462;
    const wp::float32 var_463 = 1e-15;
    bool var_464;
    wp::mat_t<3, 3, wp::float32> var_465;
    wp::vec_t<3, wp::float32> var_466;
    wp::vec_t<3, wp::float32> var_467;
    wp::float32 var_468;
    wp::mat_t<3, 3, wp::float32> var_469;
    wp::mat_t<3, 3, wp::float32> var_470;
    wp::mat_t<3, 3, wp::float32> var_471;
    wp::int32 var_472;
    wp::int32 var_473;
    wp::int32 var_474;
    const wp::float32 var_475 = 0.0;
    bool var_476;
    const wp::float32 var_477 = 1.0;
    wp::float32 var_478;
    wp::float32 var_479;
    wp::float32 var_480;
    bool var_481;
    wp::float32 var_482;
    wp::float32 var_483;
    wp::vec_t<3, wp::float32> var_484;
    wp::vec_t<3, wp::float32> var_485;
    wp::vec_t<3, wp::float32> var_486;
    wp::vec_t<3, wp::float32> var_487;
    bool var_488;
    const wp::int32 var_489 = 0;
    bool var_490;
    bool var_491;
    wp::float32 var_492;
    wp::float32 var_493;
    wp::vec_t<3, wp::float32> var_494;
    wp::vec_t<3, wp::float32> var_495;
    wp::vec_t<3, wp::float32> var_496;
    wp::vec_t<3, wp::float32> var_497;
    wp::vec_t<3, wp::float32> var_498;
    wp::int32 var_499;
    wp::int32 var_500;
    wp::int32 var_501;
    bool var_502;
    wp::vec_t<3, wp::float32> var_503;
    wp::vec_t<3, wp::float32> var_504;
    wp::vec_t<3, wp::float32> var_505;
    wp::vec_t<3, wp::float32> var_506;
    wp::float32 var_507;
    wp::float32 var_508;
    wp::float32 var_509;
    wp::float32 var_510;
    wp::vec_t<3, wp::float32> var_511;
    const wp::float32 var_512 = 0.0;
    bool var_513;
    const wp::float32 var_514 = 1.0;
    wp::float32 var_515;
    wp::float32 var_516;
    wp::float32 var_517;
    bool var_518;
    wp::float32 var_519;
    wp::float32 var_520;
    wp::vec_t<3, wp::float32> var_521;
    wp::vec_t<3, wp::float32> var_522;
    wp::vec_t<3, wp::float32> var_523;
    wp::vec_t<3, wp::float32> var_524;
    bool var_525;
    bool var_526;
    wp::float32 var_527;
    wp::float32 var_528;
    wp::vec_t<3, wp::float32> var_529;
    wp::vec_t<3, wp::float32> var_530;
    wp::vec_t<3, wp::float32> var_531;
    wp::vec_t<3, wp::float32> var_532;
    wp::vec_t<3, wp::float32> var_533;
    wp::int32 var_534;
    wp::int32 var_535;
    wp::int32 var_536;
    wp::vec_t<6, wp::float32> var_537;
    const bool var_538 = true;
    //---------
    // forward
    // def _eval_rod_chains(                                                                  <L 1962>
    // worldid, f = wp.tid()                                                                  <L 2006>
    builtin_tid2d(var_0, var_1);
    // if flex_rod_chain_valid_in[worldid, f]:                                                <L 2007>
    var_2 = wp::address(var_flex_rod_chain_valid_in, var_0, var_1);
    var_4 = wp::load(var_2, var_flex_rod_chain_valid_in, var_3);
    if (var_4) {
        // return                                                                             <L 2008>
        return;
    }
    var_6 = wp::load(var_2, var_flex_rod_chain_valid_in, var_5);
    // flex_rod_chain_valid_out[worldid, f] = True                                            <L 2009>
    wp::array_store(var_flex_rod_chain_valid_out, var_0, var_1, var_7);
    // z3 = wp.vec3(0.0)                                                                      <L 2010>
    var_9 = wp::vec_t<3, wp::float32>(var_8);
    // flex_rod_chain_ok_out[worldid, f] = False                                              <L 2011>
    wp::array_store(var_flex_rod_chain_ok_out, var_0, var_1, var_10);
    // flex_rod_end_torque_out[worldid, f] = wp.spatial_vector(z3, z3)                        <L 2012>
    var_11 = wp::vec_t<6, wp::float32>(var_9, var_9);
    wp::array_store(var_flex_rod_end_torque_out, var_0, var_1, var_11);
    // if wp.static(ROD_HINGE_SIZE != 10) or not flex_rod_is_chain[f] or not flex_rod_ref_ok_in[worldid, f]:       <L 2013>
    var_12 = var_13;
    if (!var_12) {
        var_14 = wp::address(var_flex_rod_is_chain, var_1);
        var_17 = wp::load(var_14, var_flex_rod_is_chain, var_16);
        var_15 = wp::unot(var_17);
        var_12 = var_12 || var_15;
    }
    if (!var_12) {
        var_18 = wp::address(var_flex_rod_ref_ok_in, var_0, var_1);
        var_21 = wp::load(var_18, var_flex_rod_ref_ok_in, var_20);
        var_19 = wp::unot(var_21);
        var_12 = var_12 || var_19;
    }
    if (var_12) {
        // return                                                                             <L 2014>
        return;
    }
    // bendingadr = flex_bendingadr[f]                                                        <L 2016>
    var_22 = wp::address(var_flex_bendingadr, var_1);
    var_25 = wp::load(var_22, var_flex_bendingadr, var_24);
    var_23 = wp::copy(var_25);
    // hadr = flex_rod_hingeadr[f]                                                            <L 2017>
    var_26 = wp::address(var_flex_rod_hingeadr, var_1);
    var_29 = wp::load(var_26, var_flex_rod_hingeadr, var_28);
    var_27 = wp::copy(var_29);
    // eadr = flex_rod_edgeadr[f]                                                             <L 2018>
    var_30 = wp::address(var_flex_rod_edgeadr, var_1);
    var_33 = wp::load(var_30, var_flex_rod_edgeadr, var_32);
    var_31 = wp::copy(var_33);
    // nedge = flex_rod_edgenum[f]                                                            <L 2019>
    var_34 = wp::address(var_flex_rod_edgenum, var_1);
    var_37 = wp::load(var_34, var_flex_rod_edgenum, var_36);
    var_35 = wp::copy(var_37);
    // nhinge = nedge - 1                                                                     <L 2020>
    var_39 = wp::sub(var_35, var_38);
    // if bendingadr < 0 or hadr < 0 or eadr < 0 or nhinge <= 0:                              <L 2021>
    var_42 = (var_23 < var_41);
    var_40 = var_42;
    if (!var_40) {
        var_44 = (var_27 < var_43);
        var_40 = var_40 || var_44;
    }
    if (!var_40) {
        var_46 = (var_31 < var_45);
        var_40 = var_40 || var_46;
    }
    if (!var_40) {
        var_48 = (var_39 <= var_47);
        var_40 = var_40 || var_48;
    }
    if (var_40) {
        // return                                                                             <L 2022>
        return;
    }
    // va = flex_vertadr[f]                                                                   <L 2024>
    var_49 = wp::address(var_flex_vertadr, var_1);
    var_52 = wp::load(var_49, var_flex_vertadr, var_51);
    var_50 = wp::copy(var_52);
    // padr = flex_plasticadr[f]                                                              <L 2025>
    var_53 = wp::address(var_flex_plasticadr, var_1);
    var_56 = wp::load(var_53, var_flex_plasticadr, var_55);
    var_54 = wp::copy(var_56);
    // root_clamped = flex_rod_root_clamped[f]                                                <L 2026>
    var_57 = wp::address(var_flex_rod_root_clamped, var_1);
    var_60 = wp::load(var_57, var_flex_rod_root_clamped, var_59);
    var_58 = wp::copy(var_60);
    // tail_clamped = flex_rod_tail_clamped[f]                                                <L 2027>
    var_61 = wp::address(var_flex_rod_tail_clamped, var_1);
    var_64 = wp::load(var_61, var_flex_rod_tail_clamped, var_63);
    var_62 = wp::copy(var_64);
    // ok0, _anc_p, _tp_p, t_prev, u_prev, _vp_p, _l_p = support.rod_chain_edge_director(       <L 2030>
    // flex_vertadr,                                                                          <L 2031>
    // flex_plasticadr,                                                                       <L 2032>
    // flex_vertbodyid,                                                                       <L 2033>
    // flex_rod_root_clamped,                                                                 <L 2034>
    // flex_rod_tail_clamped,                                                                 <L 2035>
    // flex_rod_edgeadr,                                                                      <L 2036>
    // flex_rod_edgenum,                                                                      <L 2037>
    // flex_rodedge_vert,                                                                     <L 2038>
    // plastic_in,                                                                            <L 2039>
    // xmat_in,                                                                               <L 2040>
    // flexvert_xpos_in,                                                                      <L 2041>
    // flex_rod_frame0_loc_in,                                                                <L 2042>
    // flex_rod_frame0_ref_in,                                                                <L 2043>
    // flex_rod_tail_loc_in,                                                                  <L 2044>
    // worldid,                                                                               <L 2045>
    // f,                                                                                     <L 2046>
    // 0,                                                                                     <L 2047>
    // z3,                                                                                    <L 2048>
    // z3,                                                                                    <L 2049>
    rod_chain_edge_director_0(var_flex_vertadr, var_flex_plasticadr, var_flex_vertbodyid, var_flex_rod_root_clamped, var_flex_rod_tail_clamped, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_vert, var_plastic_in, var_xmat_in, var_flexvert_xpos_in, var_flex_rod_frame0_loc_in, var_flex_rod_frame0_ref_in, var_flex_rod_tail_loc_in, var_0, var_1, var_65, var_9, var_9, var_66, var_67, var_68, var_69, var_70, var_71, var_72);
    // if not ok0:                                                                            <L 2051>
    var_73 = wp::unot(var_66);
    if (var_73) {
        // return                                                                             <L 2052>
        return;
    }
    // has_ktheta = bool(False)                                                               <L 2054>
    var_75 = bool(var_74);
    // for h in range(nhinge):                                                                <L 2055>
    var_76 = wp::range(var_39);
    start_for_4:;
        if (iter_cmp(var_76) == 0) goto end_for_4;
        var_77 = wp::iter_next(var_76);
        // ok1, _anc_c, _tp_c, t_cur, u_cur, _vp_c, _l_c = support.rod_chain_edge_director(       <L 2056>
        // flex_vertadr,                                                                      <L 2057>
        // flex_plasticadr,                                                                   <L 2058>
        // flex_vertbodyid,                                                                   <L 2059>
        // flex_rod_root_clamped,                                                             <L 2060>
        // flex_rod_tail_clamped,                                                             <L 2061>
        // flex_rod_edgeadr,                                                                  <L 2062>
        // flex_rod_edgenum,                                                                  <L 2063>
        // flex_rodedge_vert,                                                                 <L 2064>
        // plastic_in,                                                                        <L 2065>
        // xmat_in,                                                                           <L 2066>
        // flexvert_xpos_in,                                                                  <L 2067>
        // flex_rod_frame0_loc_in,                                                            <L 2068>
        // flex_rod_frame0_ref_in,                                                            <L 2069>
        // flex_rod_tail_loc_in,                                                              <L 2070>
        // worldid,                                                                           <L 2071>
        // f,                                                                                 <L 2072>
        // h + 1,                                                                             <L 2073>
        var_79 = wp::add(var_77, var_78);
        // t_prev,                                                                            <L 2074>
        // u_prev,                                                                            <L 2075>
        rod_chain_edge_director_0(var_flex_vertadr, var_flex_plasticadr, var_flex_vertbodyid, var_flex_rod_root_clamped, var_flex_rod_tail_clamped, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_vert, var_plastic_in, var_xmat_in, var_flexvert_xpos_in, var_flex_rod_frame0_loc_in, var_flex_rod_frame0_ref_in, var_flex_rod_tail_loc_in, var_0, var_1, var_79, var_69, var_70, var_80, var_81, var_82, var_83, var_84, var_85, var_86);
        // if not ok1:                                                                        <L 2077>
        var_87 = wp::unot(var_80);
        if (var_87) {
            // return                                                                         <L 2078>
            return;
        }
        // ok_pth, _ut, _vt = support.rod_parallel_transport(t_prev, t_cur, u_prev)           <L 2079>
        rod_parallel_transport_0(var_69, var_83, var_70, var_88, var_89, var_90);
        // if not ok_pth:                                                                     <L 2080>
        var_91 = wp::unot(var_88);
        if (var_91) {
            // return                                                                         <L 2081>
            return;
        }
        // b_h = bendingadr + 1 + ROD_HINGE_SIZE * h                                          <L 2082>
        var_93 = wp::add(var_23, var_92);
        var_95 = wp::mul(var_94, var_77);
        var_96 = wp::add(var_93, var_95);
        // gv0 = va + int(flex_bending[b_h + 0])                                              <L 2083>
        var_98 = wp::add(var_96, var_97);
        var_99 = wp::address(var_flex_bending, var_98);
        var_102 = wp::load(var_99, var_flex_bending, var_101);
        var_100 = wp::int(var_102);
        var_103 = wp::add(var_50, var_100);
        // gv1 = va + int(flex_bending[b_h + 1])                                              <L 2084>
        var_105 = wp::add(var_96, var_104);
        var_106 = wp::address(var_flex_bending, var_105);
        var_109 = wp::load(var_106, var_flex_bending, var_108);
        var_107 = wp::int(var_109);
        var_110 = wp::add(var_50, var_107);
        // gv2 = va + int(flex_bending[b_h + 2])                                              <L 2085>
        var_112 = wp::add(var_96, var_111);
        var_113 = wp::address(var_flex_bending, var_112);
        var_116 = wp::load(var_113, var_flex_bending, var_115);
        var_114 = wp::int(var_116);
        var_117 = wp::add(var_50, var_114);
        // ok_kb, _kb_c, _A0_c, _A1_c = _rod_hinge(                                           <L 2086>
        // flexvert_xpos_in[worldid, gv0],                                                    <L 2087>
        var_118 = wp::address(var_flexvert_xpos_in, var_0, var_103);
        // flexvert_xpos_in[worldid, gv1],                                                    <L 2088>
        var_119 = wp::address(var_flexvert_xpos_in, var_0, var_110);
        // flexvert_xpos_in[worldid, gv2],                                                    <L 2089>
        var_120 = wp::address(var_flexvert_xpos_in, var_0, var_117);
        var_126 = wp::load(var_118, var_flexvert_xpos_in, var_125);
        var_128 = wp::load(var_119, var_flexvert_xpos_in, var_127);
        var_130 = wp::load(var_120, var_flexvert_xpos_in, var_129);
        _rod_hinge_0(var_126, var_128, var_130, var_121, var_122, var_123, var_124);
        // if not ok_kb:                                                                      <L 2091>
        var_131 = wp::unot(var_121);
        if (var_131) {
            // return                                                                         <L 2092>
            return;
        }
        // if flex_bending[b_h + 5] != 0.0 or flex_bending[b_h + 6] > 0.0 or flex_bending[b_h + 9] != 0.0:       <L 2093>
        var_134 = wp::add(var_96, var_133);
        var_135 = wp::address(var_flex_bending, var_134);
        var_139 = wp::load(var_135, var_flex_bending, var_138);
        var_137 = (var_139 != var_136);
        var_132 = var_137;
        if (!var_132) {
            var_141 = wp::add(var_96, var_140);
            var_142 = wp::address(var_flex_bending, var_141);
            var_146 = wp::load(var_142, var_flex_bending, var_145);
            var_144 = (var_146 > var_143);
            var_132 = var_132 || var_144;
        }
        if (!var_132) {
            var_148 = wp::add(var_96, var_147);
            var_149 = wp::address(var_flex_bending, var_148);
            var_153 = wp::load(var_149, var_flex_bending, var_152);
            var_151 = (var_153 != var_150);
            var_132 = var_132 || var_151;
        }
        if (var_132) {
            // has_ktheta = bool(True)                                                        <L 2094>
            var_155 = bool(var_154);
        }
        var_156 = wp::where(var_132, var_155, var_75);
        // t_prev = t_cur                                                                     <L 2095>
        var_157 = wp::copy(var_83);
        // u_prev = u_cur                                                                     <L 2096>
        var_158 = wp::copy(var_84);
        wp::assign(var_69, var_157);
        wp::assign(var_70, var_158);
        wp::assign(var_75, var_156);
        goto start_for_4;
    end_for_4:;
    // q0_id = worldid % qpos0.shape[0]                                                       <L 2099>
    var_159 = &(var_qpos0.shape);
    var_162 = wp::load(var_159);
    var_161 = wp::extract(var_162, var_160);
    var_163 = wp::mod(var_0, var_161);
    // _ok0, anc0, tp0, t0, u0, v0, l0 = support.rod_chain_edge_director(                     <L 2100>
    // flex_vertadr,                                                                          <L 2101>
    // flex_plasticadr,                                                                       <L 2102>
    // flex_vertbodyid,                                                                       <L 2103>
    // flex_rod_root_clamped,                                                                 <L 2104>
    // flex_rod_tail_clamped,                                                                 <L 2105>
    // flex_rod_edgeadr,                                                                      <L 2106>
    // flex_rod_edgenum,                                                                      <L 2107>
    // flex_rodedge_vert,                                                                     <L 2108>
    // plastic_in,                                                                            <L 2109>
    // xmat_in,                                                                               <L 2110>
    // flexvert_xpos_in,                                                                      <L 2111>
    // flex_rod_frame0_loc_in,                                                                <L 2112>
    // flex_rod_frame0_ref_in,                                                                <L 2113>
    // flex_rod_tail_loc_in,                                                                  <L 2114>
    // worldid,                                                                               <L 2115>
    // f,                                                                                     <L 2116>
    // 0,                                                                                     <L 2117>
    // z3,                                                                                    <L 2118>
    // z3,                                                                                    <L 2119>
    rod_chain_edge_director_0(var_flex_vertadr, var_flex_plasticadr, var_flex_vertbodyid, var_flex_rod_root_clamped, var_flex_rod_tail_clamped, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_vert, var_plastic_in, var_xmat_in, var_flexvert_xpos_in, var_flex_rod_frame0_loc_in, var_flex_rod_frame0_ref_in, var_flex_rod_tail_loc_in, var_0, var_1, var_164, var_9, var_9, var_165, var_166, var_167, var_168, var_169, var_170, var_171);
    // jnt0 = flex_rodedge_jnt[eadr + 0]                                                      <L 2121>
    var_173 = wp::add(var_31, var_172);
    var_174 = wp::address(var_flex_rodedge_jnt, var_173);
    var_177 = wp::load(var_174, var_flex_rodedge_jnt, var_176);
    var_175 = wp::copy(var_177);
    // theta0 = (qpos_in[worldid, jnt_qposadr[jnt0]] - qpos0[q0_id, jnt_qposadr[jnt0]]) if jnt0 >= 0 else 0.0       <L 2122>
    var_179 = (var_175 >= var_178);
    if (var_179) {
        var_180 = wp::address(var_jnt_qposadr, var_175);
        var_182 = wp::load(var_180, var_jnt_qposadr, var_181);
        var_183 = wp::address(var_qpos_in, var_0, var_182);
        var_184 = wp::address(var_jnt_qposadr, var_175);
        var_186 = wp::load(var_184, var_jnt_qposadr, var_185);
        var_187 = wp::address(var_qpos0, var_163, var_186);
        var_190 = wp::load(var_183, var_qpos_in, var_189);
        var_192 = wp::load(var_187, var_qpos0, var_191);
        var_188 = wp::sub(var_190, var_192);
    }
    else {
    }
    var_194 = wp::where(var_179, var_188, var_193);
    // grad0 = float(0.0)                                                                     <L 2123>
    var_196 = wp::float(var_195);
    // ktheta0 = float(0.0)                                                                   <L 2124>
    var_198 = wp::float(var_197);
    // ge0 = z3                                                                               <L 2125>
    var_199 = wp::copy(var_9);
    // tau_b0 = z3                                                                            <L 2126>
    var_200 = wp::copy(var_9);
    // tau_bT = z3                                                                            <L 2127>
    var_201 = wp::copy(var_9);
    // for h in range(nhinge):                                                                <L 2129>
    var_202 = wp::range(var_39);
    start_for_9:;
        if (iter_cmp(var_202) == 0) goto end_for_9;
        var_203 = wp::iter_next(var_202);
        // e1 = h + 1                                                                         <L 2130>
        var_205 = wp::add(var_203, var_204);
        // _ok1, anc1, tp1, t1, u1, v1, l1 = support.rod_chain_edge_director(                 <L 2131>
        // flex_vertadr,                                                                      <L 2132>
        // flex_plasticadr,                                                                   <L 2133>
        // flex_vertbodyid,                                                                   <L 2134>
        // flex_rod_root_clamped,                                                             <L 2135>
        // flex_rod_tail_clamped,                                                             <L 2136>
        // flex_rod_edgeadr,                                                                  <L 2137>
        // flex_rod_edgenum,                                                                  <L 2138>
        // flex_rodedge_vert,                                                                 <L 2139>
        // plastic_in,                                                                        <L 2140>
        // xmat_in,                                                                           <L 2141>
        // flexvert_xpos_in,                                                                  <L 2142>
        // flex_rod_frame0_loc_in,                                                            <L 2143>
        // flex_rod_frame0_ref_in,                                                            <L 2144>
        // flex_rod_tail_loc_in,                                                              <L 2145>
        // worldid,                                                                           <L 2146>
        // f,                                                                                 <L 2147>
        // e1,                                                                                <L 2148>
        // t0,                                                                                <L 2149>
        // u0,                                                                                <L 2150>
        rod_chain_edge_director_0(var_flex_vertadr, var_flex_plasticadr, var_flex_vertbodyid, var_flex_rod_root_clamped, var_flex_rod_tail_clamped, var_flex_rod_edgeadr, var_flex_rod_edgenum, var_flex_rodedge_vert, var_plastic_in, var_xmat_in, var_flexvert_xpos_in, var_flex_rod_frame0_loc_in, var_flex_rod_frame0_ref_in, var_flex_rod_tail_loc_in, var_0, var_1, var_205, var_168, var_169, var_206, var_207, var_208, var_209, var_210, var_211, var_212);
        // jnt1 = flex_rodedge_jnt[eadr + e1]                                                 <L 2152>
        var_213 = wp::add(var_31, var_205);
        var_214 = wp::address(var_flex_rodedge_jnt, var_213);
        var_217 = wp::load(var_214, var_flex_rodedge_jnt, var_216);
        var_215 = wp::copy(var_217);
        // theta1 = (qpos_in[worldid, jnt_qposadr[jnt1]] - qpos0[q0_id, jnt_qposadr[jnt1]]) if jnt1 >= 0 else 0.0       <L 2153>
        var_219 = (var_215 >= var_218);
        if (var_219) {
            var_220 = wp::address(var_jnt_qposadr, var_215);
            var_222 = wp::load(var_220, var_jnt_qposadr, var_221);
            var_223 = wp::address(var_qpos_in, var_0, var_222);
            var_224 = wp::address(var_jnt_qposadr, var_215);
            var_226 = wp::load(var_224, var_jnt_qposadr, var_225);
            var_227 = wp::address(var_qpos0, var_163, var_226);
            var_230 = wp::load(var_223, var_qpos_in, var_229);
            var_232 = wp::load(var_227, var_qpos0, var_231);
            var_228 = wp::sub(var_230, var_232);
        }
        else {
        }
        var_234 = wp::where(var_219, var_228, var_233);
        // grad1 = float(0.0)                                                                 <L 2154>
        var_236 = wp::float(var_235);
        // ktheta1 = float(0.0)                                                               <L 2155>
        var_238 = wp::float(var_237);
        // ge1 = z3                                                                           <L 2156>
        var_239 = wp::copy(var_9);
        // _ok_pth, u_trans, v_trans = support.rod_parallel_transport(t0, t1, u0)             <L 2158>
        rod_parallel_transport_0(var_168, var_209, var_169, var_240, var_241, var_242);
        // dpsi_h = wp.atan2(wp.dot(u1, v_trans), wp.dot(u1, u_trans))                        <L 2159>
        var_243 = wp::dot(var_210, var_242);
        var_244 = wp::dot(var_210, var_241);
        var_245 = wp::atan2(var_243, var_244);
        // if padr >= 0 and anc0 and anc1:                                                    <L 2160>
        var_248 = (var_54 >= var_247);
        var_246 = var_248;
        if (var_246) {
            var_246 = var_246 && var_166;
        }
        if (var_246) {
            var_246 = var_246 && var_207;
        }
        if (var_246) {
            // psi_prev = plastic_in[worldid, padr + 6 * nedge + h]                           <L 2161>
            var_250 = wp::mul(var_249, var_35);
            var_251 = wp::add(var_54, var_250);
            var_252 = wp::add(var_251, var_203);
            var_253 = wp::address(var_plastic_in, var_0, var_252);
            var_256 = wp::load(var_253, var_plastic_in, var_255);
            var_254 = wp::copy(var_256);
            // jump = dpsi_h - psi_prev                                                       <L 2162>
            var_257 = wp::sub(var_245, var_254);
            // dpsi_h -= 2.0 * wp.pi * wp.round(jump / (2.0 * wp.pi))                         <L 2163>
            var_260 = wp::mul(var_258, var_259);
            var_263 = wp::mul(var_261, var_262);
            var_264 = wp::div(var_257, var_263);
            var_265 = wp::round(var_264);
            var_266 = wp::mul(var_260, var_265);
            var_267 = wp::sub(var_245, var_266);
        }
        var_268 = wp::where(var_246, var_267, var_245);
        // b_h = bendingadr + 1 + ROD_HINGE_SIZE * h                                          <L 2165>
        var_270 = wp::add(var_23, var_269);
        var_271 = wp::mul(var_94, var_203);
        var_272 = wp::add(var_270, var_271);
        // v0_h = va + int(flex_bending[b_h + 0])                                             <L 2166>
        var_274 = wp::add(var_272, var_273);
        var_275 = wp::address(var_flex_bending, var_274);
        var_278 = wp::load(var_275, var_flex_bending, var_277);
        var_276 = wp::int(var_278);
        var_279 = wp::add(var_50, var_276);
        // v1_h = va + int(flex_bending[b_h + 1])                                             <L 2167>
        var_281 = wp::add(var_272, var_280);
        var_282 = wp::address(var_flex_bending, var_281);
        var_285 = wp::load(var_282, var_flex_bending, var_284);
        var_283 = wp::int(var_285);
        var_286 = wp::add(var_50, var_283);
        // v2_h = va + int(flex_bending[b_h + 2])                                             <L 2168>
        var_288 = wp::add(var_272, var_287);
        var_289 = wp::address(var_flex_bending, var_288);
        var_292 = wp::load(var_289, var_flex_bending, var_291);
        var_290 = wp::int(var_292);
        var_293 = wp::add(var_50, var_290);
        // _ok_kb, kb_h, _A0_h, _A1_h = _rod_hinge(                                           <L 2169>
        // flexvert_xpos_in[worldid, v0_h],                                                   <L 2170>
        var_294 = wp::address(var_flexvert_xpos_in, var_0, var_279);
        // flexvert_xpos_in[worldid, v1_h],                                                   <L 2171>
        var_295 = wp::address(var_flexvert_xpos_in, var_0, var_286);
        // flexvert_xpos_in[worldid, v2_h],                                                   <L 2172>
        var_296 = wp::address(var_flexvert_xpos_in, var_0, var_293);
        var_302 = wp::load(var_294, var_flexvert_xpos_in, var_301);
        var_304 = wp::load(var_295, var_flexvert_xpos_in, var_303);
        var_306 = wp::load(var_296, var_flexvert_xpos_in, var_305);
        _rod_hinge_0(var_302, var_304, var_306, var_297, var_298, var_299, var_300);
        // k1 = flex_bending[b_h + 4]                                                         <L 2175>
        var_308 = wp::add(var_272, var_307);
        var_309 = wp::address(var_flex_bending, var_308);
        var_312 = wp::load(var_309, var_flex_bending, var_311);
        var_310 = wp::copy(var_312);
        // k2 = k1 + flex_bending[b_h + 5]                                                    <L 2176>
        var_314 = wp::add(var_272, var_313);
        var_315 = wp::address(var_flex_bending, var_314);
        var_318 = wp::load(var_315, var_flex_bending, var_317);
        var_316 = wp::add(var_310, var_318);
        // kt = flex_bending[b_h + 8]                                                         <L 2177>
        var_320 = wp::add(var_272, var_319);
        var_321 = wp::address(var_flex_bending, var_320);
        var_324 = wp::load(var_321, var_flex_bending, var_323);
        var_322 = wp::copy(var_324);
        // kd1 = wp.sqrt(k1 * k2)                                                             <L 2178>
        var_325 = wp::mul(var_310, var_316);
        var_326 = wp::sqrt(var_325);
        // om0_h = flex_rodhinge_om0_in[worldid, hadr + h]                                    <L 2179>
        var_327 = wp::add(var_27, var_203);
        var_328 = wp::address(var_flex_rodhinge_om0_in, var_0, var_327);
        var_331 = wp::load(var_328, var_flex_rodhinge_om0_in, var_330);
        var_329 = wp::copy(var_331);
        // w1_0 = om0_h[0]                                                                    <L 2180>
        var_333 = wp::extract(var_329, var_332);
        // w2_0 = om0_h[1]                                                                    <L 2181>
        var_335 = wp::extract(var_329, var_334);
        // c0 = wp.cos(theta0)                                                                <L 2183>
        var_336 = wp::cos(var_194);
        // s0 = wp.sin(theta0)                                                                <L 2184>
        var_337 = wp::sin(var_194);
        // m1_0 = c0 * u0 + s0 * v0                                                           <L 2185>
        var_338 = wp::mul(var_336, var_169);
        var_339 = wp::mul(var_337, var_170);
        var_340 = wp::add(var_338, var_339);
        // m2_0 = -s0 * u0 + c0 * v0                                                          <L 2186>
        var_341 = wp::neg(var_337);
        var_342 = wp::mul(var_341, var_169);
        var_343 = wp::mul(var_336, var_170);
        var_344 = wp::add(var_342, var_343);
        // om0_0 = wp.dot(kb_h, u0)                                                           <L 2187>
        var_345 = wp::dot(var_298, var_169);
        // om0_1 = wp.dot(kb_h, v0)                                                           <L 2188>
        var_346 = wp::dot(var_298, var_170);
        // w1_s0 = c0 * om0_0 + s0 * om0_1                                                    <L 2189>
        var_347 = wp::mul(var_336, var_345);
        var_348 = wp::mul(var_337, var_346);
        var_349 = wp::add(var_347, var_348);
        // w2_s0 = -s0 * om0_0 + c0 * om0_1                                                   <L 2190>
        var_350 = wp::neg(var_337);
        var_351 = wp::mul(var_350, var_345);
        var_352 = wp::mul(var_336, var_346);
        var_353 = wp::add(var_351, var_352);
        // dw1_0 = w1_s0 - w1_0                                                               <L 2191>
        var_354 = wp::sub(var_349, var_333);
        // dw2_0 = w2_s0 - w2_0                                                               <L 2192>
        var_355 = wp::sub(var_353, var_335);
        // grad0 += k1 * dw1_0 * w2_s0 - k2 * dw2_0 * w1_s0                                   <L 2193>
        var_356 = wp::mul(var_310, var_354);
        var_357 = wp::mul(var_356, var_353);
        var_358 = wp::mul(var_316, var_355);
        var_359 = wp::mul(var_358, var_349);
        var_360 = wp::sub(var_357, var_359);
        var_361 = wp::add(var_196, var_360);
        // if has_ktheta:                                                                     <L 2194>
        var_362 = wp::copy(var_75);
        if (var_362) {
            // ktheta0 += wp.max(0.0, k1 * (w2_s0 * w2_s0 - dw1_0 * w1_s0) + k2 * (w1_s0 * w1_s0 - dw2_0 * w2_s0))       <L 2195>
            var_364 = wp::mul(var_353, var_353);
            var_365 = wp::mul(var_354, var_349);
            var_366 = wp::sub(var_364, var_365);
            var_367 = wp::mul(var_310, var_366);
            var_368 = wp::mul(var_349, var_349);
            var_369 = wp::mul(var_355, var_353);
            var_370 = wp::sub(var_368, var_369);
            var_371 = wp::mul(var_316, var_370);
            var_372 = wp::add(var_367, var_371);
            var_373 = wp::max(var_363, var_372);
            var_374 = wp::add(var_198, var_373);
        }
        var_375 = wp::where(var_362, var_374, var_198);
        // c1 = wp.cos(theta1)                                                                <L 2197>
        var_376 = wp::cos(var_234);
        // s1 = wp.sin(theta1)                                                                <L 2198>
        var_377 = wp::sin(var_234);
        // m1_1 = c1 * u1 + s1 * v1                                                           <L 2199>
        var_378 = wp::mul(var_376, var_210);
        var_379 = wp::mul(var_377, var_211);
        var_380 = wp::add(var_378, var_379);
        // m2_1 = -s1 * u1 + c1 * v1                                                          <L 2200>
        var_381 = wp::neg(var_377);
        var_382 = wp::mul(var_381, var_210);
        var_383 = wp::mul(var_376, var_211);
        var_384 = wp::add(var_382, var_383);
        // om1_0 = wp.dot(kb_h, u1)                                                           <L 2201>
        var_385 = wp::dot(var_298, var_210);
        // om1_1 = wp.dot(kb_h, v1)                                                           <L 2202>
        var_386 = wp::dot(var_298, var_211);
        // w1_s1 = c1 * om1_0 + s1 * om1_1                                                    <L 2203>
        var_387 = wp::mul(var_376, var_385);
        var_388 = wp::mul(var_377, var_386);
        var_389 = wp::add(var_387, var_388);
        // w2_s1 = -s1 * om1_0 + c1 * om1_1                                                   <L 2204>
        var_390 = wp::neg(var_377);
        var_391 = wp::mul(var_390, var_385);
        var_392 = wp::mul(var_376, var_386);
        var_393 = wp::add(var_391, var_392);
        // dw1_1 = w1_s1 - w1_0                                                               <L 2205>
        var_394 = wp::sub(var_389, var_333);
        // dw2_1 = w2_s1 - w2_0                                                               <L 2206>
        var_395 = wp::sub(var_393, var_335);
        // grad1 += k1 * dw1_1 * w2_s1 - k2 * dw2_1 * w1_s1                                   <L 2207>
        var_396 = wp::mul(var_310, var_394);
        var_397 = wp::mul(var_396, var_393);
        var_398 = wp::mul(var_316, var_395);
        var_399 = wp::mul(var_398, var_389);
        var_400 = wp::sub(var_397, var_399);
        var_401 = wp::add(var_236, var_400);
        // if has_ktheta:                                                                     <L 2208>
        var_402 = wp::copy(var_75);
        if (var_402) {
            // ktheta1 += wp.max(0.0, k1 * (w2_s1 * w2_s1 - dw1_1 * w1_s1) + k2 * (w1_s1 * w1_s1 - dw2_1 * w2_s1))       <L 2209>
            var_404 = wp::mul(var_393, var_393);
            var_405 = wp::mul(var_394, var_389);
            var_406 = wp::sub(var_404, var_405);
            var_407 = wp::mul(var_310, var_406);
            var_408 = wp::mul(var_389, var_389);
            var_409 = wp::mul(var_395, var_393);
            var_410 = wp::sub(var_408, var_409);
            var_411 = wp::mul(var_316, var_410);
            var_412 = wp::add(var_407, var_411);
            var_413 = wp::max(var_403, var_412);
            var_414 = wp::add(var_238, var_413);
        }
        var_415 = wp::where(var_402, var_414, var_238);
        // dtheta = theta1 - theta0 + dpsi_h                                                  <L 2211>
        var_416 = wp::sub(var_234, var_194);
        var_417 = wp::add(var_416, var_268);
        // tau_h = 2.0 * kt * dtheta                                                          <L 2212>
        var_419 = wp::mul(var_418, var_322);
        var_420 = wp::mul(var_419, var_417);
        // grad0 -= tau_h                                                                     <L 2213>
        var_421 = wp::sub(var_361, var_420);
        // grad1 += tau_h                                                                     <L 2214>
        var_422 = wp::add(var_401, var_420);
        // ge0 += (tau_h / (2.0 * l0)) * kb_h                                                 <L 2215>
        var_424 = wp::mul(var_423, var_171);
        var_425 = wp::div(var_420, var_424);
        var_426 = wp::mul(var_425, var_298);
        var_427 = wp::add(var_199, var_426);
        // ge1 += (tau_h / (2.0 * l1)) * kb_h                                                 <L 2216>
        var_429 = wp::mul(var_428, var_212);
        var_430 = wp::div(var_420, var_429);
        var_431 = wp::mul(var_430, var_298);
        var_432 = wp::add(var_239, var_431);
        // g_kb = (k1 * dw1_0) * m1_0 + (k2 * dw2_0) * m2_0 + (k1 * dw1_1) * m1_1 + (k2 * dw2_1) * m2_1       <L 2218>
        var_433 = wp::mul(var_310, var_354);
        var_434 = wp::mul(var_433, var_340);
        var_435 = wp::mul(var_316, var_355);
        var_436 = wp::mul(var_435, var_344);
        var_437 = wp::add(var_434, var_436);
        var_438 = wp::mul(var_310, var_394);
        var_439 = wp::mul(var_438, var_380);
        var_440 = wp::add(var_437, var_439);
        var_441 = wp::mul(var_316, var_395);
        var_442 = wp::mul(var_441, var_384);
        var_443 = wp::add(var_440, var_442);
        // Wk_h = k1 * (wp.outer(m1_0, m1_0) + wp.outer(m1_1, m1_1)) + k2 * (wp.outer(m2_0, m2_0) + wp.outer(m2_1, m2_1))       <L 2219>
        var_444 = wp::outer(var_340, var_340);
        var_445 = wp::outer(var_380, var_380);
        var_446 = wp::add(var_444, var_445);
        var_447 = wp::mul(var_310, var_446);
        var_448 = wp::outer(var_344, var_344);
        var_449 = wp::outer(var_384, var_384);
        var_450 = wp::add(var_448, var_449);
        var_451 = wp::mul(var_316, var_450);
        var_452 = wp::add(var_447, var_451);
        // Wd_iso = kd1 * (wp.outer(m1_0, m1_0) + wp.outer(m1_1, m1_1)) + k2 * (wp.outer(m2_0, m2_0) + wp.outer(m2_1, m2_1))       <L 2220>
        var_453 = wp::outer(var_340, var_340);
        var_454 = wp::outer(var_380, var_380);
        var_455 = wp::add(var_453, var_454);
        var_456 = wp::mul(var_326, var_455);
        var_457 = wp::outer(var_344, var_344);
        var_458 = wp::outer(var_384, var_384);
        var_459 = wp::add(var_457, var_458);
        var_460 = wp::mul(var_316, var_459);
        var_461 = wp::add(var_456, var_460);
        // r_kb = wp.length(kb_h)                                                             <L 2221>
        var_462 = wp::length(var_298);
        // if r_kb < MJ_MINVAL:                                                               <L 2222>
        var_464 = (var_462 < var_463);
        if (var_464) {
            // Wd_h = Wd_iso                                                                  <L 2223>
            var_465 = wp::copy(var_461);
        }
        else {
            // n_kb = kb_h / r_kb                                                             <L 2225>
            var_466 = wp::div(var_298, var_462);
            // keff2 = wp.dot(n_kb, Wd_iso * n_kb)                                            <L 2226>
            var_467 = wp::mul(var_461, var_466);
            var_468 = wp::dot(var_466, var_467);
            // Wd_h = keff2 * wp.outer(n_kb, n_kb)                                            <L 2227>
            var_469 = wp::outer(var_466, var_466);
            var_470 = wp::mul(var_468, var_469);
        }
        var_471 = wp::where(var_464, var_465, var_470);
        // flex_rodhinge_g_out[worldid, hadr + h] = g_kb                                      <L 2229>
        var_472 = wp::add(var_27, var_203);
        wp::array_store(var_flex_rodhinge_g_out, var_0, var_472, var_443);
        // flex_rodhinge_Wk_out[worldid, hadr + h] = Wk_h                                     <L 2230>
        var_473 = wp::add(var_27, var_203);
        wp::array_store(var_flex_rodhinge_Wk_out, var_0, var_473, var_452);
        // flex_rodhinge_Wd_out[worldid, hadr + h] = Wd_h                                     <L 2231>
        var_474 = wp::add(var_27, var_203);
        wp::array_store(var_flex_rodhinge_Wd_out, var_0, var_474, var_471);
        // if grad0 != 0.0:                                                                   <L 2233>
        var_476 = (var_421 != var_475);
        if (var_476) {
            // d0_edge = 1.0 + wp.dot(tp0, t0)                                                <L 2234>
            var_478 = wp::dot(var_167, var_168);
            var_479 = wp::add(var_477, var_478);
            // denom0 = l0 * d0_edge                                                          <L 2235>
            var_480 = wp::mul(var_171, var_479);
            // if denom0 >= MJ_MINVAL:                                                        <L 2236>
            var_481 = (var_480 >= var_463);
            if (var_481) {
                // ge0 += (-grad0 / denom0) * wp.cross(tp0, t0)                               <L 2237>
                var_482 = wp::neg(var_421);
                var_483 = wp::div(var_482, var_480);
                var_484 = wp::cross(var_167, var_168);
                var_485 = wp::mul(var_483, var_484);
                var_486 = wp::add(var_427, var_485);
            }
            var_487 = wp::where(var_481, var_486, var_427);
            // if h == 0 and root_clamped and d0_edge >= MJ_MINVAL:                           <L 2238>
            var_490 = (var_203 == var_489);
            var_488 = var_490;
            if (var_488) {
                var_488 = var_488 && var_58;
            }
            if (var_488) {
                var_491 = (var_479 >= var_463);
                var_488 = var_488 && var_491;
            }
            if (var_488) {
                // tau_b0 = (-grad0 / d0_edge) * (tp0 + t0)                                   <L 2239>
                var_492 = wp::neg(var_421);
                var_493 = wp::div(var_492, var_479);
                var_494 = wp::add(var_167, var_168);
                var_495 = wp::mul(var_493, var_494);
            }
            var_496 = wp::where(var_488, var_495, var_200);
        }
        var_497 = wp::where(var_476, var_487, var_427);
        var_498 = wp::where(var_476, var_496, var_200);
        // flex_rodedge_grad_out[worldid, eadr + h] = grad0                                   <L 2241>
        var_499 = wp::add(var_31, var_203);
        wp::array_store(var_flex_rodedge_grad_out, var_0, var_499, var_421);
        // flex_rodedge_frc_out[worldid, eadr + h] = ge0                                      <L 2242>
        var_500 = wp::add(var_31, var_203);
        wp::array_store(var_flex_rodedge_frc_out, var_0, var_500, var_497);
        // flex_rodedge_ktheta_out[worldid, eadr + h] = ktheta0                               <L 2243>
        var_501 = wp::add(var_31, var_203);
        wp::array_store(var_flex_rodedge_ktheta_out, var_0, var_501, var_375);
        // anc0 = anc1                                                                        <L 2245>
        var_502 = wp::copy(var_207);
        // tp0 = tp1                                                                          <L 2246>
        var_503 = wp::copy(var_208);
        // t0 = t1                                                                            <L 2247>
        var_504 = wp::copy(var_209);
        // u0 = u1                                                                            <L 2248>
        var_505 = wp::copy(var_210);
        // v0 = v1                                                                            <L 2249>
        var_506 = wp::copy(var_211);
        // l0 = l1                                                                            <L 2250>
        var_507 = wp::copy(var_212);
        // theta0 = theta1                                                                    <L 2251>
        var_508 = wp::copy(var_234);
        // grad0 = grad1                                                                      <L 2252>
        var_509 = wp::copy(var_422);
        // ktheta0 = ktheta1                                                                  <L 2253>
        var_510 = wp::copy(var_415);
        // ge0 = ge1                                                                          <L 2254>
        var_511 = wp::copy(var_432);
        wp::assign(var_96, var_272);
        wp::assign(var_166, var_502);
        wp::assign(var_167, var_503);
        wp::assign(var_168, var_504);
        wp::assign(var_169, var_505);
        wp::assign(var_170, var_506);
        wp::assign(var_171, var_507);
        wp::assign(var_194, var_508);
        wp::assign(var_196, var_509);
        wp::assign(var_198, var_510);
        wp::assign(var_199, var_511);
        wp::assign(var_200, var_498);
        goto start_for_9;
    end_for_9:;
    // if grad0 != 0.0:                                                                       <L 2256>
    var_513 = (var_196 != var_512);
    if (var_513) {
        // dT_edge = 1.0 + wp.dot(tp0, t0)                                                    <L 2257>
        var_515 = wp::dot(var_167, var_168);
        var_516 = wp::add(var_514, var_515);
        // denom_last = l0 * dT_edge                                                          <L 2258>
        var_517 = wp::mul(var_171, var_516);
        // if denom_last >= MJ_MINVAL:                                                        <L 2259>
        var_518 = (var_517 >= var_463);
        if (var_518) {
            // ge0 += (-grad0 / denom_last) * wp.cross(tp0, t0)                               <L 2260>
            var_519 = wp::neg(var_196);
            var_520 = wp::div(var_519, var_517);
            var_521 = wp::cross(var_167, var_168);
            var_522 = wp::mul(var_520, var_521);
            var_523 = wp::add(var_199, var_522);
        }
        var_524 = wp::where(var_518, var_523, var_199);
        // if tail_clamped and dT_edge >= MJ_MINVAL:                                          <L 2261>
        var_525 = var_62;
        if (var_525) {
            var_526 = (var_516 >= var_463);
            var_525 = var_525 && var_526;
        }
        if (var_525) {
            // tau_bT = (-grad0 / dT_edge) * (tp0 + t0)                                       <L 2262>
            var_527 = wp::neg(var_196);
            var_528 = wp::div(var_527, var_516);
            var_529 = wp::add(var_167, var_168);
            var_530 = wp::mul(var_528, var_529);
        }
        var_531 = wp::where(var_525, var_530, var_201);
    }
    var_532 = wp::where(var_513, var_524, var_199);
    var_533 = wp::where(var_513, var_531, var_201);
    // flex_rodedge_grad_out[worldid, eadr + nhinge] = grad0                                  <L 2264>
    var_534 = wp::add(var_31, var_39);
    wp::array_store(var_flex_rodedge_grad_out, var_0, var_534, var_196);
    // flex_rodedge_frc_out[worldid, eadr + nhinge] = ge0                                     <L 2265>
    var_535 = wp::add(var_31, var_39);
    wp::array_store(var_flex_rodedge_frc_out, var_0, var_535, var_532);
    // flex_rodedge_ktheta_out[worldid, eadr + nhinge] = ktheta0                              <L 2266>
    var_536 = wp::add(var_31, var_39);
    wp::array_store(var_flex_rodedge_ktheta_out, var_0, var_536, var_198);
    // flex_rod_end_torque_out[worldid, f] = wp.spatial_vector(tau_b0, tau_bT)                <L 2267>
    var_537 = wp::vec_t<6, wp::float32>(var_200, var_533);
    wp::array_store(var_flex_rod_end_torque_out, var_0, var_1, var_537);
    // flex_rod_chain_ok_out[worldid, f] = True                                               <L 2268>
    wp::array_store(var_flex_rod_chain_ok_out, var_0, var_1, var_538);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _eval_rod_chains_f6ed0c28_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__eval_rod_chains_f6ed0c28 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _eval_rod_chains_f6ed0c28_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _eval_rod_chains_f6ed0c28_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _eval_rod_chains_f6ed0c28_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__eval_rod_chains_f6ed0c28 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _eval_rod_chains_f6ed0c28_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _eval_rod_chains_f6ed0c28_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__eval_rod_chains_f6ed0c28 *_wp_args)
{
    _eval_rod_chains_f6ed0c28_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


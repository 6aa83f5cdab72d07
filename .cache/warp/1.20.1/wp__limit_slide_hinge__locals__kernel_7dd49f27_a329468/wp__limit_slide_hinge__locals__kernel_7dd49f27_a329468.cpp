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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/constraint.py:129
static wp::vec_t<3, wp::float32> _contact_kbimp_0(
    wp::int32 var_opt_disableflags,
    wp::float32 var_timestep,
    wp::vec_t<2, wp::float32> var_solref,
    wp::vec_t<5, wp::float32> var_solimp,
    wp::float32 var_pos_imp,
    bool var_is_discrete)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 0;
    wp::float32 var_5;
    const wp::int32 var_6 = 1;
    wp::float32 var_7;
    const wp::int32 var_8 = 2;
    wp::float32 var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 3;
    wp::float32 var_12;
    const wp::int32 var_13 = 4;
    wp::float32 var_14;
    bool var_15;
    const wp::int32 var_16 = 4096;
    wp::int32 var_17;
    bool var_18;
    bool var_19;
    const wp::float32 var_20 = 2.0;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    const wp::float32 var_24 = 0.0001;
    const wp::float32 var_25 = 0.0001;
    const wp::float32 var_26 = 0.9999;
    const wp::float32 var_27 = 0.9999;
    wp::float32 var_28;
    const wp::float32 var_29 = 0.0001;
    const wp::float32 var_30 = 0.0001;
    const wp::float32 var_31 = 0.9999;
    const wp::float32 var_32 = 0.9999;
    wp::float32 var_33;
    const wp::float32 var_34 = 1e-15;
    const wp::float32 var_35 = 1e-15;
    wp::float32 var_36;
    const wp::float32 var_37 = 0.0001;
    const wp::float32 var_38 = 0.0001;
    const wp::float32 var_39 = 0.9999;
    const wp::float32 var_40 = 0.9999;
    wp::float32 var_41;
    const wp::float32 var_42 = 1.0;
    wp::float32 var_43;
    wp::float32 var_44;
    const wp::int32 var_45 = 0;
    wp::float32 var_46;
    const wp::float32 var_47 = 0.0;
    bool var_48;
    const wp::int32 var_49 = 0;
    wp::float32 var_50;
    wp::float32 var_51;
    const wp::float32 var_52 = 1e-15;
    const wp::float32 var_53 = 1e-15;
    wp::float32 var_54;
    wp::float32 var_55;
    const wp::float32 var_56 = 1.0;
    const wp::float32 var_57 = 1e-15;
    const wp::float32 var_58 = 1e-15;
    wp::float32 var_59;
    wp::float32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    const wp::int32 var_66 = 1;
    wp::float32 var_67;
    const wp::float32 var_68 = 0.0;
    bool var_69;
    const wp::int32 var_70 = 1;
    wp::float32 var_71;
    wp::float32 var_72;
    const wp::float32 var_73 = 1e-15;
    const wp::float32 var_74 = 1e-15;
    wp::float32 var_75;
    wp::float32 var_76;
    const wp::float32 var_77 = 2.0;
    const wp::float32 var_78 = 1e-15;
    const wp::float32 var_79 = 1e-15;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32 var_84;
    wp::float32 var_85;
    bool var_86;
    bool var_87;
    const wp::float32 var_88 = 1e-15;
    bool var_89;
    const wp::float32 var_90 = 0.5;
    wp::float32 var_91;
    wp::float32 var_92;
    const wp::float32 var_93 = 0.0;
    bool var_94;
    wp::float32 var_95;
    const wp::float32 var_96 = 1.0;
    bool var_97;
    wp::float32 var_98;
    const wp::float32 var_99 = 1.0;
    bool var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    bool var_104;
    const wp::float32 var_105 = 1.0;
    const wp::float32 var_106 = 1.0;
    wp::float32 var_107;
    wp::float32 var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    wp::float32 var_115;
    const wp::float32 var_116 = 1.0;
    const wp::float32 var_117 = 1.0;
    const wp::float32 var_118 = 1.0;
    wp::float32 var_119;
    const wp::float32 var_120 = 1.0;
    wp::float32 var_121;
    wp::float32 var_122;
    wp::float32 var_123;
    const wp::float32 var_124 = 1.0;
    wp::float32 var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    wp::float32 var_129;
    wp::float32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    wp::float32 var_133;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::float32 var_138;
    wp::vec_t<3, wp::float32> var_139;
    //---------
    // forward
    // def _contact_kbimp(                                                                    <L 130>
    // timeconst = solref[0]                                                                  <L 141>
    var_1 = wp::extract(var_solref, var_0);
    // dampratio = solref[1]                                                                  <L 142>
    var_3 = wp::extract(var_solref, var_2);
    // dmin = solimp[0]                                                                       <L 143>
    var_5 = wp::extract(var_solimp, var_4);
    // dmax = solimp[1]                                                                       <L 144>
    var_7 = wp::extract(var_solimp, var_6);
    // width_raw = solimp[2]                                                                  <L 145>
    var_9 = wp::extract(var_solimp, var_8);
    // width = width_raw                                                                      <L 146>
    var_10 = wp::copy(var_9);
    // mid = solimp[3]                                                                        <L 147>
    var_12 = wp::extract(var_solimp, var_11);
    // power = solimp[4]                                                                      <L 148>
    var_14 = wp::extract(var_solimp, var_13);
    // if not (opt_disableflags & DisableBit.REFSAFE) and not is_discrete:                    <L 150>
    var_17 = wp::bit_and(var_opt_disableflags, var_16);
    var_18 = wp::unot(var_17);
    var_15 = var_18;
    if (var_15) {
        var_19 = wp::unot(var_is_discrete);
        var_15 = var_15 && var_19;
    }
    if (var_15) {
        // timeconst = wp.max(timeconst, 2.0 * timestep)                                      <L 151>
        var_21 = wp::mul(var_20, var_timestep);
        var_22 = wp::max(var_1, var_21);
    }
    var_23 = wp::where(var_15, var_22, var_1);
    // dmin = wp.clamp(dmin, types.MJ_MINIMP, types.MJ_MAXIMP)                                <L 153>
    var_28 = wp::clamp(var_5, var_25, var_27);
    // dmax = wp.clamp(dmax, types.MJ_MINIMP, types.MJ_MAXIMP)                                <L 154>
    var_33 = wp::clamp(var_7, var_30, var_32);
    // width = wp.max(types.MJ_MINVAL, width)                                                 <L 155>
    var_36 = wp::max(var_35, var_10);
    // mid = wp.clamp(mid, types.MJ_MINIMP, types.MJ_MAXIMP)                                  <L 156>
    var_41 = wp::clamp(var_12, var_38, var_40);
    // power = wp.max(1.0, power)                                                             <L 157>
    var_43 = wp::max(var_42, var_14);
    // dmax_sq = dmax * dmax                                                                  <L 160>
    var_44 = wp::mul(var_33, var_33);
    // if solref[0] <= 0.0:                                                                   <L 163>
    var_46 = wp::extract(var_solref, var_45);
    var_48 = (var_46 <= var_47);
    if (var_48) {
        // k = -solref[0] / wp.max(types.MJ_MINVAL, dmax_sq)                                  <L 164>
        var_50 = wp::extract(var_solref, var_49);
        var_51 = wp::neg(var_50);
        var_54 = wp::max(var_53, var_44);
        var_55 = wp::div(var_51, var_54);
    }
    else {
        // k = 1.0 / wp.max(types.MJ_MINVAL, dmax_sq * timeconst * timeconst * dampratio * dampratio)       <L 166>
        var_59 = wp::mul(var_44, var_23);
        var_60 = wp::mul(var_59, var_23);
        var_61 = wp::mul(var_60, var_3);
        var_62 = wp::mul(var_61, var_3);
        var_63 = wp::max(var_58, var_62);
        var_64 = wp::div(var_56, var_63);
    }
    var_65 = wp::where(var_48, var_55, var_64);
    // if solref[1] <= 0.0:                                                                   <L 167>
    var_67 = wp::extract(var_solref, var_66);
    var_69 = (var_67 <= var_68);
    if (var_69) {
        // b = -solref[1] / wp.max(types.MJ_MINVAL, dmax)                                     <L 168>
        var_71 = wp::extract(var_solref, var_70);
        var_72 = wp::neg(var_71);
        var_75 = wp::max(var_74, var_33);
        var_76 = wp::div(var_72, var_75);
    }
    else {
        // b = 2.0 / wp.max(types.MJ_MINVAL, dmax * timeconst)                                <L 170>
        var_80 = wp::mul(var_33, var_23);
        var_81 = wp::max(var_79, var_80);
        var_82 = wp::div(var_77, var_81);
    }
    var_83 = wp::where(var_69, var_76, var_82);
    // imp_x = wp.abs(pos_imp) / width                                                        <L 172>
    var_84 = wp::abs(var_pos_imp);
    var_85 = wp::div(var_84, var_36);
    // if dmin == dmax or width_raw <= types.MJ_MINVAL:                                       <L 175>
    var_87 = (var_28 == var_33);
    var_86 = var_87;
    if (!var_86) {
        var_89 = (var_9 <= var_88);
        var_86 = var_86 || var_89;
    }
    if (var_86) {
        // imp = 0.5 * (dmin + dmax)                                                          <L 176>
        var_91 = wp::add(var_28, var_33);
        var_92 = wp::mul(var_90, var_91);
    }
    else {
        // elif imp_x <= 0.0:                                                                 <L 177>
        var_94 = (var_85 <= var_93);
        if (var_94) {
            // imp = dmin                                                                     <L 178>
            var_95 = wp::copy(var_28);
        }
        else {
            // elif imp_x >= 1.0:                                                             <L 179>
            var_97 = (var_85 >= var_96);
            if (var_97) {
                // imp = dmax                                                                 <L 180>
                var_98 = wp::copy(var_33);
            }
            else {
                // elif power == 1.0:                                                         <L 181>
                var_100 = (var_43 == var_99);
                if (var_100) {
                    // imp = dmin + imp_x * (dmax - dmin)                                     <L 182>
                    var_101 = wp::sub(var_33, var_28);
                    var_102 = wp::mul(var_85, var_101);
                    var_103 = wp::add(var_28, var_102);
                }
                else {
                    // elif imp_x <= mid:                                                     <L 183>
                    var_104 = (var_85 <= var_41);
                    if (var_104) {
                        // imp_y = (1.0 / wp.pow(mid, power - 1.0)) * wp.pow(imp_x, power)       <L 184>
                        var_107 = wp::sub(var_43, var_106);
                        var_108 = wp::pow(var_41, var_107);
                        var_109 = wp::div(var_105, var_108);
                        var_110 = wp::pow(var_85, var_43);
                        var_111 = wp::mul(var_109, var_110);
                        // imp = wp.clamp(dmin + imp_y * (dmax - dmin), dmin, dmax)           <L 185>
                        var_112 = wp::sub(var_33, var_28);
                        var_113 = wp::mul(var_111, var_112);
                        var_114 = wp::add(var_28, var_113);
                        var_115 = wp::clamp(var_114, var_28, var_33);
                    }
                    else {
                        // imp_y = 1.0 - (1.0 / wp.pow(1.0 - mid, power - 1.0)) * wp.pow(1.0 - imp_x, power)       <L 187>
                        var_119 = wp::sub(var_118, var_41);
                        var_121 = wp::sub(var_43, var_120);
                        var_122 = wp::pow(var_119, var_121);
                        var_123 = wp::div(var_117, var_122);
                        var_125 = wp::sub(var_124, var_85);
                        var_126 = wp::pow(var_125, var_43);
                        var_127 = wp::mul(var_123, var_126);
                        var_128 = wp::sub(var_116, var_127);
                        // imp = wp.clamp(dmin + imp_y * (dmax - dmin), dmin, dmax)           <L 188>
                        var_129 = wp::sub(var_33, var_28);
                        var_130 = wp::mul(var_128, var_129);
                        var_131 = wp::add(var_28, var_130);
                        var_132 = wp::clamp(var_131, var_28, var_33);
                    }
                    var_133 = wp::where(var_104, var_111, var_128);
                    var_134 = wp::where(var_104, var_115, var_132);
                }
                var_135 = wp::where(var_100, var_103, var_134);
            }
            var_136 = wp::where(var_97, var_98, var_135);
        }
        var_137 = wp::where(var_94, var_95, var_136);
    }
    var_138 = wp::where(var_86, var_92, var_137);
    // return wp.vec3(k, b, imp)                                                              <L 190>
    var_139 = wp::vec_t<3, wp::float32>(var_65, var_83, var_138);
    return var_139;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/constraint.py:193
static wp::float32 _efc_D_0(
    wp::float32 var_invweight,
    wp::float32 var_imp)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 1.0;
    const wp::float32 var_1 = 1.0;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::float32 var_5 = 1e-15;
    const wp::float32 var_6 = 1e-15;
    wp::float32 var_7;
    wp::float32 var_8;
    //---------
    // forward
    // def _efc_D(invweight: float, imp: float) -> float:                                     <L 194>
    // return 1.0 / wp.max(invweight * (1.0 - imp) / imp, types.MJ_MINVAL)                    <L 195>
    var_2 = wp::sub(var_1, var_imp);
    var_3 = wp::mul(var_invweight, var_2);
    var_4 = wp::div(var_3, var_imp);
    var_7 = wp::max(var_4, var_6);
    var_8 = wp::div(var_0, var_7);
    return var_8;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/constraint.py:198
static void _efc_row_0(
    wp::int32 var_opt_disableflags,
    wp::int32 var_worldid,
    wp::float32 var_timestep,
    wp::int32 var_efcid,
    wp::float32 var_pos_aref,
    wp::float32 var_pos_imp,
    wp::float32 var_invweight,
    wp::vec_t<2, wp::float32> var_solref,
    wp::vec_t<5, wp::float32> var_solimp,
    wp::float32 var_margin,
    wp::float32 var_vel,
    wp::float32 var_frictionloss,
    wp::int32 var_type,
    wp::int32 var_id,
    bool var_is_discrete,
    wp::float32 var_aref_shift,
    wp::array_t<wp::int32> var_type_out,
    wp::array_t<wp::int32> var_id_out,
    wp::array_t<wp::float32> var_pos_out,
    wp::array_t<wp::float32> var_margin_out,
    wp::array_t<wp::float32> var_D_out,
    wp::array_t<wp::float32> var_vel_out,
    wp::array_t<wp::float32> var_aref_out,
    wp::array_t<wp::float32> var_frictionloss_out)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    bool var_1;
    const wp::int32 var_2 = 1;
    bool var_3;
    const wp::int32 var_4 = 2;
    bool var_5;
    const wp::float32 var_6 = 0.0;
    const wp::int32 var_7 = 0;
    wp::float32 var_8;
    wp::float32 var_9;
    const wp::int32 var_10 = 1;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::float32 var_13;
    bool var_14;
    wp::float32 var_15;
    bool var_16;
    const wp::int32 var_17 = 4096;
    wp::int32 var_18;
    bool var_19;
    const wp::int32 var_20 = 0;
    wp::float32 var_21;
    const wp::float32 var_22 = 0.0;
    bool var_23;
    const wp::float32 var_24 = 0.0;
    bool var_25;
    bool var_26;
    const wp::int32 var_27 = 3;
    bool var_28;
    const wp::int32 var_29 = 4;
    bool var_30;
    const wp::int32 var_31 = 5;
    bool var_32;
    const wp::int32 var_33 = 6;
    bool var_34;
    const wp::int32 var_35 = 7;
    bool var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    const wp::float32 var_39 = 1.0;
    bool var_40;
    const wp::float32 var_41 = 0.9999;
    const wp::float32 var_42 = 1.0;
    wp::float32 var_43;
    wp::float32 var_44;
    const wp::float32 var_45 = 1.0;
    const wp::float32 var_46 = 0.9999;
    wp::float32 var_47;
    wp::float32 var_48;
    wp::float32 var_49;
    const wp::float32 var_50 = 1.0;
    wp::float32 var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32 var_54;
    const wp::float32 var_55 = 0.0;
    const wp::float32 var_56 = 2.0;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::float32 var_59;
    wp::float32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    const wp::float32 var_65 = 1.0;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::float32 var_68;
    wp::float32 var_69;
    wp::float32 var_70;
    const wp::float32 var_71 = 1e-15;
    const wp::float32 var_72 = 1e-15;
    const wp::float32 var_73 = 1.0;
    wp::float32 var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    wp::float32 var_77;
    const wp::float32 var_78 = 1e-15;
    const wp::float32 var_79 = 1e-15;
    const wp::float32 var_80 = 1.0;
    const wp::float32 var_81 = 0.9999;
    wp::float32 var_82;
    wp::float32 var_83;
    const wp::float32 var_84 = 0.9999;
    wp::float32 var_85;
    wp::float32 var_86;
    wp::float32 var_87;
    wp::float32 var_88;
    const wp::float32 var_89 = 1.0;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float32 var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::float32 var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::float32 var_104;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float32 var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    //---------
    // forward
    // def _efc_row(                                                                          <L 199>
    // kbimp = _contact_kbimp(opt_disableflags, timestep, solref, solimp, pos_imp, is_discrete)       <L 229>
    var_0 = _contact_kbimp_0(var_opt_disableflags, var_timestep, var_solref, var_solimp, var_pos_imp, var_is_discrete);
    // k = 0.0 if (type == ConstraintType.FRICTION_DOF or type == ConstraintType.FRICTION_TENDON) else kbimp[0]       <L 230>
    var_3 = (var_type == var_2);
    var_1 = var_3;
    if (!var_1) {
        var_5 = (var_type == var_4);
        var_1 = var_1 || var_5;
    }
    if (var_1) {
    }
    else {
        var_8 = wp::extract(var_0, var_7);
    }
    var_9 = wp::where(var_1, var_6, var_8);
    // b = kbimp[1]                                                                           <L 231>
    var_11 = wp::extract(var_0, var_10);
    // imp = kbimp[2]                                                                         <L 232>
    var_13 = wp::extract(var_0, var_12);
    // if is_discrete:                                                                        <L 234>
    var_14 = wp::copy(var_is_discrete);
    if (var_14) {
        // timestep_sq = timestep * timestep                                                  <L 235>
        var_15 = wp::mul(var_timestep, var_timestep);
        // if (                                                                               <L 237>
        // not (opt_disableflags & DisableBit.REFSAFE)                                        <L 238>
        var_18 = wp::bit_and(var_opt_disableflags, var_17);
        var_19 = wp::unot(var_18);
        var_16 = var_19;
        if (var_16) {
            // and solref[0] > 0.0                                                            <L 239>
            var_21 = wp::extract(var_solref, var_20);
            var_23 = (var_21 > var_22);
            var_16 = var_16 && var_23;
        }
        if (var_16) {
            // and k > 0.0                                                                    <L 240>
            var_25 = (var_9 > var_24);
            var_16 = var_16 && var_25;
        }
        if (var_16) {
            // type == ConstraintType.LIMIT_JOINT                                             <L 242>
            var_28 = (var_type == var_27);
            var_26 = var_28;
            if (!var_26) {
                // or type == ConstraintType.LIMIT_TENDON                                     <L 243>
                var_30 = (var_type == var_29);
                var_26 = var_26 || var_30;
            }
            if (!var_26) {
                // or type == ConstraintType.CONTACT_FRICTIONLESS                             <L 244>
                var_32 = (var_type == var_31);
                var_26 = var_26 || var_32;
            }
            if (!var_26) {
                // or type == ConstraintType.CONTACT_PYRAMIDAL                                <L 245>
                var_34 = (var_type == var_33);
                var_26 = var_26 || var_34;
            }
            if (!var_26) {
                // or type == ConstraintType.CONTACT_ELLIPTIC                                 <L 246>
                var_36 = (var_type == var_35);
                var_26 = var_26 || var_36;
            }
            var_16 = var_16 && var_26;
        }
        if (var_16) {
            // excess = timestep_sq * k * imp                                                 <L 249>
            var_37 = wp::mul(var_15, var_9);
            var_38 = wp::mul(var_37, var_13);
            // if excess > 1.0:                                                               <L 250>
            var_40 = (var_38 > var_39);
            if (var_40) {
                // fmax = math.safe_div(types.MJ_MAXIMP * (1.0 - imp), imp * (1.0 - types.MJ_MAXIMP))       <L 251>
                var_43 = wp::sub(var_42, var_13);
                var_44 = wp::mul(var_41, var_43);
                var_47 = wp::sub(var_45, var_46);
                var_48 = wp::mul(var_13, var_47);
                var_49 = safe_div_0(var_44, var_48);
                // k = 1.0 / (timestep_sq * imp)                                              <L 252>
                var_51 = wp::mul(var_15, var_13);
                var_52 = wp::div(var_50, var_51);
                // b = wp.min(b / wp.sqrt(excess), wp.max(0.0, fmax - 2.0) / timestep)        <L 253>
                var_53 = wp::sqrt(var_38);
                var_54 = wp::div(var_11, var_53);
                var_57 = wp::sub(var_49, var_56);
                var_58 = wp::max(var_55, var_57);
                var_59 = wp::div(var_58, var_timestep);
                var_60 = wp::min(var_54, var_59);
            }
            var_61 = wp::where(var_40, var_52, var_9);
            var_62 = wp::where(var_40, var_60, var_11);
        }
        var_63 = wp::where(var_16, var_61, var_9);
        var_64 = wp::where(var_16, var_62, var_11);
        // f = 1.0 + timestep * b + timestep_sq * k * imp                                     <L 255>
        var_66 = wp::mul(var_timestep, var_64);
        var_67 = wp::add(var_65, var_66);
        var_68 = wp::mul(var_15, var_63);
        var_69 = wp::mul(var_68, var_13);
        var_70 = wp::add(var_67, var_69);
        // R0 = wp.max(types.MJ_MINVAL, (1.0 - imp) * invweight / imp)                        <L 256>
        var_74 = wp::sub(var_73, var_13);
        var_75 = wp::mul(var_74, var_invweight);
        var_76 = wp::div(var_75, var_13);
        var_77 = wp::max(var_72, var_76);
        // Rmin = wp.max(types.MJ_MINVAL, (1.0 - types.MJ_MAXIMP) * invweight / types.MJ_MAXIMP)       <L 257>
        var_82 = wp::sub(var_80, var_81);
        var_83 = wp::mul(var_82, var_invweight);
        var_85 = wp::div(var_83, var_84);
        var_86 = wp::max(var_79, var_85);
        // R = wp.max(R0 / f, Rmin)                                                           <L 258>
        var_87 = wp::div(var_77, var_70);
        var_88 = wp::max(var_87, var_86);
        // D_out[worldid, efcid] = 1.0 / R                                                    <L 259>
        var_90 = wp::div(var_89, var_88);
        wp::array_store(var_D_out, var_worldid, var_efcid, var_90);
        // aref_out[worldid, efcid] = (-k * imp * pos_aref - (b + timestep * k * imp) * vel - aref_shift) / f       <L 260>
        var_91 = wp::neg(var_63);
        var_92 = wp::mul(var_91, var_13);
        var_93 = wp::mul(var_92, var_pos_aref);
        var_94 = wp::mul(var_timestep, var_63);
        var_95 = wp::mul(var_94, var_13);
        var_96 = wp::add(var_64, var_95);
        var_97 = wp::mul(var_96, var_vel);
        var_98 = wp::sub(var_93, var_97);
        var_99 = wp::sub(var_98, var_aref_shift);
        var_100 = wp::div(var_99, var_70);
        wp::array_store(var_aref_out, var_worldid, var_efcid, var_100);
    }
    else {
        // D_out[worldid, efcid] = _efc_D(invweight, imp)                                     <L 262>
        var_101 = _efc_D_0(var_invweight, var_13);
        wp::array_store(var_D_out, var_worldid, var_efcid, var_101);
        // aref_out[worldid, efcid] = -k * imp * pos_aref - b * vel - aref_shift              <L 263>
        var_102 = wp::neg(var_9);
        var_103 = wp::mul(var_102, var_13);
        var_104 = wp::mul(var_103, var_pos_aref);
        var_105 = wp::mul(var_11, var_vel);
        var_106 = wp::sub(var_104, var_105);
        var_107 = wp::sub(var_106, var_aref_shift);
        wp::array_store(var_aref_out, var_worldid, var_efcid, var_107);
    }
    var_108 = wp::where(var_14, var_63, var_9);
    var_109 = wp::where(var_14, var_64, var_11);
    // vel_out[worldid, efcid] = vel                                                          <L 265>
    wp::array_store(var_vel_out, var_worldid, var_efcid, var_vel);
    // pos_out[worldid, efcid] = pos_aref + margin                                            <L 266>
    var_110 = wp::add(var_pos_aref, var_margin);
    wp::array_store(var_pos_out, var_worldid, var_efcid, var_110);
    // margin_out[worldid, efcid] = margin                                                    <L 267>
    wp::array_store(var_margin_out, var_worldid, var_efcid, var_margin);
    // frictionloss_out[worldid, efcid] = frictionloss                                        <L 268>
    wp::array_store(var_frictionloss_out, var_worldid, var_efcid, var_frictionloss);
    // type_out[worldid, efcid] = type                                                        <L 269>
    wp::array_store(var_type_out, var_worldid, var_efcid, var_type);
    // id_out[worldid, efcid] = id                                                            <L 270>
    wp::array_store(var_id_out, var_worldid, var_efcid, var_id);
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/constraint.py:129
static void adj__contact_kbimp_0(
    wp::int32 var_opt_disableflags,
    wp::float32 var_timestep,
    wp::vec_t<2, wp::float32> var_solref,
    wp::vec_t<5, wp::float32> var_solimp,
    wp::float32 var_pos_imp,
    bool var_is_discrete,
    wp::int32 & adj_opt_disableflags,
    wp::float32 & adj_timestep,
    wp::vec_t<2, wp::float32> & adj_solref,
    wp::vec_t<5, wp::float32> & adj_solimp,
    wp::float32 & adj_pos_imp,
    bool & adj_is_discrete,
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/constraint.py:193
static void adj__efc_D_0(
    wp::float32 var_invweight,
    wp::float32 var_imp,
    wp::float32 & adj_invweight,
    wp::float32 & adj_imp,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/constraint.py:198
static void adj__efc_row_0(
    wp::int32 var_opt_disableflags,
    wp::int32 var_worldid,
    wp::float32 var_timestep,
    wp::int32 var_efcid,
    wp::float32 var_pos_aref,
    wp::float32 var_pos_imp,
    wp::float32 var_invweight,
    wp::vec_t<2, wp::float32> var_solref,
    wp::vec_t<5, wp::float32> var_solimp,
    wp::float32 var_margin,
    wp::float32 var_vel,
    wp::float32 var_frictionloss,
    wp::int32 var_type,
    wp::int32 var_id,
    bool var_is_discrete,
    wp::float32 var_aref_shift,
    wp::array_t<wp::int32> var_type_out,
    wp::array_t<wp::int32> var_id_out,
    wp::array_t<wp::float32> var_pos_out,
    wp::array_t<wp::float32> var_margin_out,
    wp::array_t<wp::float32> var_D_out,
    wp::array_t<wp::float32> var_vel_out,
    wp::array_t<wp::float32> var_aref_out,
    wp::array_t<wp::float32> var_frictionloss_out,
    wp::int32 & adj_opt_disableflags,
    wp::int32 & adj_worldid,
    wp::float32 & adj_timestep,
    wp::int32 & adj_efcid,
    wp::float32 & adj_pos_aref,
    wp::float32 & adj_pos_imp,
    wp::float32 & adj_invweight,
    wp::vec_t<2, wp::float32> & adj_solref,
    wp::vec_t<5, wp::float32> & adj_solimp,
    wp::float32 & adj_margin,
    wp::float32 & adj_vel,
    wp::float32 & adj_frictionloss,
    wp::int32 & adj_type,
    wp::int32 & adj_id,
    bool & adj_is_discrete,
    wp::float32 & adj_aref_shift,
    wp::array_t<wp::int32> & adj_type_out,
    wp::array_t<wp::int32> & adj_id_out,
    wp::array_t<wp::float32> & adj_pos_out,
    wp::array_t<wp::float32> & adj_margin_out,
    wp::array_t<wp::float32> & adj_D_out,
    wp::array_t<wp::float32> & adj_vel_out,
    wp::array_t<wp::float32> & adj_aref_out,
    wp::array_t<wp::float32> & adj_frictionloss_out)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__limit_slide_hinge__locals__kernel_4a06648d {
    wp::int32 nv;
    wp::array_t<wp::float32> opt_timestep;
    wp::int32 opt_disableflags;
    wp::array_t<wp::int32> jnt_qposadr;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::vec_t<2, wp::float32>> jnt_solref;
    wp::array_t<wp::vec_t<5, wp::float32>> jnt_solimp;
    wp::array_t<wp::vec_t<2, wp::float32>> jnt_range;
    wp::array_t<wp::float32> jnt_margin;
    wp::array_t<wp::float32> dof_invweight0;
    wp::array_t<wp::int32> jnt_limited_slide_hinge_adr;
    wp::array_t<wp::float32> qpos_in;
    wp::array_t<wp::float32> qvel_in;
    wp::int32 njmax_in;
    wp::int32 njmax_nnz_in;
    wp::array_t<wp::int32> nl_out;
    wp::array_t<wp::int32> nefc_out;
    wp::array_t<wp::int32> efc_type_out;
    wp::array_t<wp::int32> efc_id_out;
    wp::array_t<wp::int32> efc_jtdaj_adr_out;
    wp::array_t<wp::int32> efc_jtdaj_nrow_out;
    wp::array_t<wp::int32> efc_jtdaj_nblock_out;
    wp::array_t<wp::int32> efc_J_rownnz_out;
    wp::array_t<wp::int32> efc_J_rowadr_out;
    wp::array_t<wp::int32> efc_J_colind_out;
    wp::array_t<wp::float32> efc_J_out;
    wp::array_t<wp::float32> efc_pos_out;
    wp::array_t<wp::float32> efc_margin_out;
    wp::array_t<wp::float32> efc_D_out;
    wp::array_t<wp::float32> efc_vel_out;
    wp::array_t<wp::float32> efc_aref_out;
    wp::array_t<wp::float32> efc_frictionloss_out;
    wp::array_t<wp::int32> efc_nnz_out;
};


template <bool wp_linear_contiguous>
static void _limit_slide_hinge__locals__kernel_4a06648d_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__limit_slide_hinge__locals__kernel_4a06648d *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nv = _wp_args->nv;
    wp::array_t<wp::float32> var_opt_timestep = _wp_args->opt_timestep;
    wp::int32 var_opt_disableflags = _wp_args->opt_disableflags;
    wp::array_t<wp::int32> var_jnt_qposadr = _wp_args->jnt_qposadr;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::vec_t<2, wp::float32>> var_jnt_solref = _wp_args->jnt_solref;
    wp::array_t<wp::vec_t<5, wp::float32>> var_jnt_solimp = _wp_args->jnt_solimp;
    wp::array_t<wp::vec_t<2, wp::float32>> var_jnt_range = _wp_args->jnt_range;
    wp::array_t<wp::float32> var_jnt_margin = _wp_args->jnt_margin;
    wp::array_t<wp::float32> var_dof_invweight0 = _wp_args->dof_invweight0;
    wp::array_t<wp::int32> var_jnt_limited_slide_hinge_adr = _wp_args->jnt_limited_slide_hinge_adr;
    wp::array_t<wp::float32> var_qpos_in = _wp_args->qpos_in;
    wp::array_t<wp::float32> var_qvel_in = _wp_args->qvel_in;
    wp::int32 var_njmax_in = _wp_args->njmax_in;
    wp::int32 var_njmax_nnz_in = _wp_args->njmax_nnz_in;
    wp::array_t<wp::int32> var_nl_out = _wp_args->nl_out;
    wp::array_t<wp::int32> var_nefc_out = _wp_args->nefc_out;
    wp::array_t<wp::int32> var_efc_type_out = _wp_args->efc_type_out;
    wp::array_t<wp::int32> var_efc_id_out = _wp_args->efc_id_out;
    wp::array_t<wp::int32> var_efc_jtdaj_adr_out = _wp_args->efc_jtdaj_adr_out;
    wp::array_t<wp::int32> var_efc_jtdaj_nrow_out = _wp_args->efc_jtdaj_nrow_out;
    wp::array_t<wp::int32> var_efc_jtdaj_nblock_out = _wp_args->efc_jtdaj_nblock_out;
    wp::array_t<wp::int32> var_efc_J_rownnz_out = _wp_args->efc_J_rownnz_out;
    wp::array_t<wp::int32> var_efc_J_rowadr_out = _wp_args->efc_J_rowadr_out;
    wp::array_t<wp::int32> var_efc_J_colind_out = _wp_args->efc_J_colind_out;
    wp::array_t<wp::float32> var_efc_J_out = _wp_args->efc_J_out;
    wp::array_t<wp::float32> var_efc_pos_out = _wp_args->efc_pos_out;
    wp::array_t<wp::float32> var_efc_margin_out = _wp_args->efc_margin_out;
    wp::array_t<wp::float32> var_efc_D_out = _wp_args->efc_D_out;
    wp::array_t<wp::float32> var_efc_vel_out = _wp_args->efc_vel_out;
    wp::array_t<wp::float32> var_efc_aref_out = _wp_args->efc_aref_out;
    wp::array_t<wp::float32> var_efc_frictionloss_out = _wp_args->efc_frictionloss_out;
    wp::array_t<wp::int32> var_efc_nnz_out = _wp_args->efc_nnz_out;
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
    wp::vec_t<2, wp::float32>* var_11;
    wp::vec_t<2, wp::float32> var_12;
    const wp::int32 var_13 = 2;
    wp::vec_t<2, wp::float32> var_14;
    wp::int32* var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 2;
    wp::float32 var_21;
    wp::shape_t* var_22;
    const wp::int32 var_23 = 0;
    wp::int32 var_24;
    wp::shape_t var_25;
    wp::int32 var_26;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 2;
    wp::float32 var_30;
    const wp::int32 var_31 = 0;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::int32 var_34 = 1;
    wp::float32 var_35;
    wp::float32 var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 0;
    bool var_40;
    bool var_41;
    const wp::int32 var_42 = 0;
    wp::int32 var_43;
    const bool var_44 = false;
    const wp::int32 var_45 = 1;
    wp::int32 var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    bool var_49;
    const bool var_50 = false;
    wp::int32* var_51;
    wp::int32 var_52;
    const wp::int32 var_53 = 1;
    wp::int32 var_54;
    bool var_55;
    wp::float32 var_56;
    const wp::float32 var_57 = 2.0;
    wp::float32 var_58;
    const wp::float32 var_59 = 1.0;
    wp::float32 var_60;
    const bool var_61 = false;
    wp::range_t var_62;
    wp::int32 var_63;
    const wp::float32 var_64 = 0.0;
    wp::float32* var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 2;
    wp::float32 var_68;
    wp::shape_t* var_69;
    const wp::int32 var_70 = 0;
    wp::int32 var_71;
    wp::shape_t var_72;
    wp::int32 var_73;
    wp::shape_t* var_74;
    const wp::int32 var_75 = 0;
    wp::int32 var_76;
    wp::shape_t var_77;
    wp::int32 var_78;
    wp::shape_t* var_79;
    const wp::int32 var_80 = 0;
    wp::int32 var_81;
    wp::shape_t var_82;
    wp::int32 var_83;
    wp::shape_t* var_84;
    const wp::int32 var_85 = 0;
    wp::int32 var_86;
    wp::shape_t var_87;
    wp::int32 var_88;
    wp::float32* var_89;
    wp::float32* var_90;
    wp::vec_t<2, wp::float32>* var_91;
    wp::vec_t<5, wp::float32>* var_92;
    const wp::float32 var_93 = 0.0;
    const wp::int32 var_94 = 3;
    const wp::int32 var_95 = 3;
    const bool var_96 = false;
    const wp::float32 var_97 = 0.0;
    const wp::int32 var_98 = 1;
    wp::float32 var_99;
    const wp::int32 var_100 = 2;
    wp::float32 var_101;
    const wp::int32 var_102 = 2;
    wp::vec_t<2, wp::float32> var_103;
    const wp::int32 var_104 = 2;
    wp::vec_t<5, wp::float32> var_105;
    //---------
    // forward
    // def kernel(                                                                            <L 2189>
    // worldid, jntlimitedid = wp.tid()                                                       <L 2228>
    builtin_tid2d(var_0, var_1);
    // jntid = jnt_limited_slide_hinge_adr[jntlimitedid]                                      <L 2229>
    var_2 = wp::address(var_jnt_limited_slide_hinge_adr, var_1);
    var_5 = wp::load(var_2, var_jnt_limited_slide_hinge_adr, var_4);
    var_3 = wp::copy(var_5);
    // jnt_range_id = worldid % jnt_range.shape[0]                                            <L 2230>
    var_6 = &(var_jnt_range.shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    var_10 = wp::mod(var_0, var_8);
    // jntrange = jnt_range[jnt_range_id, jntid]                                              <L 2231>
    var_11 = wp::address(var_jnt_range, var_10, var_3);
    var_14 = wp::load(var_11, var_jnt_range, var_13);
    var_12 = wp::copy(var_14);
    // qpos = qpos_in[worldid, jnt_qposadr[jntid]]                                            <L 2233>
    var_15 = wp::address(var_jnt_qposadr, var_3);
    var_17 = wp::load(var_15, var_jnt_qposadr, var_16);
    var_18 = wp::address(var_qpos_in, var_0, var_17);
    var_21 = wp::load(var_18, var_qpos_in, var_20);
    var_19 = wp::copy(var_21);
    // jnt_margin_id = worldid % jnt_margin.shape[0]                                          <L 2234>
    var_22 = &(var_jnt_margin.shape);
    var_25 = wp::load(var_22);
    var_24 = wp::extract(var_25, var_23);
    var_26 = wp::mod(var_0, var_24);
    // jntmargin = jnt_margin[jnt_margin_id, jntid]                                           <L 2235>
    var_27 = wp::address(var_jnt_margin, var_26, var_3);
    var_30 = wp::load(var_27, var_jnt_margin, var_29);
    var_28 = wp::copy(var_30);
    // dist_min, dist_max = qpos - jntrange[0], jntrange[1] - qpos                            <L 2236>
    var_32 = wp::extract(var_12, var_31);
    var_33 = wp::sub(var_19, var_32);
    var_35 = wp::extract(var_12, var_34);
    var_36 = wp::sub(var_35, var_19);
    // pos = wp.min(dist_min, dist_max) - jntmargin                                           <L 2237>
    var_37 = wp::min(var_33, var_36);
    var_38 = wp::sub(var_37, var_28);
    // active = pos < 0                                                                       <L 2238>
    var_40 = (var_38 < var_39);
    // if active:                                                                             <L 2240>
    var_41 = wp::copy(var_40);
    if (var_41) {
        // rowadr = int(0)                                                                    <L 2241>
        var_43 = wp::int(var_42);
        // if wp.static(is_sparse):                                                           <L 2242>
        // wp.atomic_add(nl_out, worldid, 1)  # kernel_analyzer: ignore[atomic]               <L 2247>
        var_46 = wp::atomic_add(var_nl_out, var_0, var_45);
        // efcid = wp.atomic_add(nefc_out, worldid, 1)  # kernel_analyzer: ignore[atomic]       <L 2248>
        var_48 = wp::atomic_add(var_nefc_out, var_0, var_47);
        // if efcid >= njmax_in:                                                              <L 2250>
        var_49 = (var_48 >= var_njmax_in);
        if (var_49) {
            // return                                                                         <L 2251>
            return;
        }
        // if wp.static(is_sparse and newton):                                                <L 2253>
        // dofadr = jnt_dofadr[jntid]                                                         <L 2258>
        var_51 = wp::address(var_jnt_dofadr, var_3);
        var_54 = wp::load(var_51, var_jnt_dofadr, var_53);
        var_52 = wp::copy(var_54);
        // J = float(dist_min < dist_max) * 2.0 - 1.0                                         <L 2260>
        var_55 = (var_33 < var_36);
        var_56 = wp::float(var_55);
        var_58 = wp::mul(var_56, var_57);
        var_60 = wp::sub(var_58, var_59);
        // if wp.static(is_sparse):                                                           <L 2262>
        // for i in range(nv):                                                                <L 2268>
        var_62 = wp::range(var_nv);
        start_for_1:;
            if (iter_cmp(var_62) == 0) goto end_for_1;
            var_63 = wp::iter_next(var_62);
            // efc_J_out[worldid, efcid, i] = 0.0                                             <L 2269>
            wp::array_store(var_efc_J_out, var_0, var_48, var_63, var_64);
            goto start_for_1;
        end_for_1:;
        // efc_J_out[worldid, efcid, dofadr] = J                                              <L 2270>
        wp::array_store(var_efc_J_out, var_0, var_48, var_52, var_60);
        // Jqvel = J * qvel_in[worldid, dofadr]                                               <L 2272>
        var_65 = wp::address(var_qvel_in, var_0, var_52);
        var_68 = wp::load(var_65, var_qvel_in, var_67);
        var_66 = wp::mul(var_60, var_68);
        // dof_invweight0_id = worldid % dof_invweight0.shape[0]                              <L 2274>
        var_69 = &(var_dof_invweight0.shape);
        var_72 = wp::load(var_69);
        var_71 = wp::extract(var_72, var_70);
        var_73 = wp::mod(var_0, var_71);
        // jnt_solref_id = worldid % jnt_solref.shape[0]                                      <L 2275>
        var_74 = &(var_jnt_solref.shape);
        var_77 = wp::load(var_74);
        var_76 = wp::extract(var_77, var_75);
        var_78 = wp::mod(var_0, var_76);
        // jnt_solimp_id = worldid % jnt_solimp.shape[0]                                      <L 2276>
        var_79 = &(var_jnt_solimp.shape);
        var_82 = wp::load(var_79);
        var_81 = wp::extract(var_82, var_80);
        var_83 = wp::mod(var_0, var_81);
        // _efc_row(                                                                          <L 2277>
        // opt_disableflags,                                                                  <L 2278>
        // worldid,                                                                           <L 2279>
        // opt_timestep[worldid % opt_timestep.shape[0]],                                     <L 2280>
        var_84 = &(var_opt_timestep.shape);
        var_87 = wp::load(var_84);
        var_86 = wp::extract(var_87, var_85);
        var_88 = wp::mod(var_0, var_86);
        var_89 = wp::address(var_opt_timestep, var_88);
        // efcid,                                                                             <L 2281>
        // pos,                                                                               <L 2282>
        // pos,                                                                               <L 2283>
        // dof_invweight0[dof_invweight0_id, dofadr],                                         <L 2284>
        var_90 = wp::address(var_dof_invweight0, var_73, var_52);
        // jnt_solref[jnt_solref_id, jntid],                                                  <L 2285>
        var_91 = wp::address(var_jnt_solref, var_78, var_3);
        // jnt_solimp[jnt_solimp_id, jntid],                                                  <L 2286>
        var_92 = wp::address(var_jnt_solimp, var_83, var_3);
        // jntmargin,                                                                         <L 2287>
        // Jqvel,                                                                             <L 2288>
        // 0.0,                                                                               <L 2289>
        // ConstraintType.LIMIT_JOINT,                                                        <L 2290>
        // jntid,                                                                             <L 2291>
        // is_discrete,                                                                       <L 2292>
        // 0.0,                                                                               <L 2293>
        // efc_type_out,                                                                      <L 2294>
        // efc_id_out,                                                                        <L 2295>
        // efc_pos_out,                                                                       <L 2296>
        // efc_margin_out,                                                                    <L 2297>
        // efc_D_out,                                                                         <L 2298>
        // efc_vel_out,                                                                       <L 2299>
        // efc_aref_out,                                                                      <L 2300>
        // efc_frictionloss_out,                                                              <L 2301>
        var_99 = wp::load(var_89, var_opt_timestep, var_98);
        var_101 = wp::load(var_90, var_dof_invweight0, var_100);
        var_103 = wp::load(var_91, var_jnt_solref, var_102);
        var_105 = wp::load(var_92, var_jnt_solimp, var_104);
        _efc_row_0(var_opt_disableflags, var_0, var_99, var_48, var_38, var_38, var_101, var_103, var_105, var_28, var_66, var_93, var_95, var_3, var_96, var_97, var_efc_type_out, var_efc_id_out, var_efc_pos_out, var_efc_margin_out, var_efc_D_out, var_efc_vel_out, var_efc_aref_out, var_efc_frictionloss_out);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _limit_slide_hinge__locals__kernel_4a06648d_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__limit_slide_hinge__locals__kernel_4a06648d *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _limit_slide_hinge__locals__kernel_4a06648d_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _limit_slide_hinge__locals__kernel_4a06648d_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _limit_slide_hinge__locals__kernel_4a06648d_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__limit_slide_hinge__locals__kernel_4a06648d *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _limit_slide_hinge__locals__kernel_4a06648d_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _limit_slide_hinge__locals__kernel_4a06648d_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__limit_slide_hinge__locals__kernel_4a06648d *_wp_args)
{
    _limit_slide_hinge__locals__kernel_4a06648d_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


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

struct wp_args__solve_init_jaref_kernel__locals__kernel_9549ab06 {
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::float32> qacc_in;
    wp::array_t<wp::int32> efc_J_rownnz_in;
    wp::array_t<wp::int32> efc_J_rowadr_in;
    wp::array_t<wp::int32> efc_J_colind_in;
    wp::array_t<wp::float32> efc_J_in;
    wp::array_t<wp::float32> efc_aref_in;
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::float32> ctx_Jaref_out;
};


template <bool wp_linear_contiguous>
static void _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_kernel_forward(
    wp::launch_bounds_t<3> dim,
    size_t task_index,
    wp_args__solve_init_jaref_kernel__locals__kernel_9549ab06 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::float32> var_qacc_in = _wp_args->qacc_in;
    wp::array_t<wp::int32> var_efc_J_rownnz_in = _wp_args->efc_J_rownnz_in;
    wp::array_t<wp::int32> var_efc_J_rowadr_in = _wp_args->efc_J_rowadr_in;
    wp::array_t<wp::int32> var_efc_J_colind_in = _wp_args->efc_J_colind_in;
    wp::array_t<wp::float32> var_efc_J_in = _wp_args->efc_J_in;
    wp::array_t<wp::float32> var_efc_aref_in = _wp_args->efc_aref_in;
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::float32> var_ctx_Jaref_out = _wp_args->ctx_Jaref_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32* var_3;
    bool var_4;
    const wp::int32 var_5 = 1;
    wp::int32 var_6;
    const wp::float32 var_7 = 0.0;
    wp::float32 var_8;
    const bool var_9 = false;
    const bool var_10 = true;
    const wp::int32 var_11 = 0;
    wp::float32* var_12;
    wp::float32* var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 3;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 1;
    wp::float32* var_21;
    wp::float32* var_22;
    wp::float32 var_23;
    const wp::int32 var_24 = 3;
    wp::float32 var_25;
    const wp::int32 var_26 = 2;
    wp::float32 var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 2;
    wp::float32* var_30;
    wp::float32* var_31;
    wp::float32 var_32;
    const wp::int32 var_33 = 3;
    wp::float32 var_34;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    wp::float32 var_37;
    const wp::int32 var_38 = 3;
    wp::float32* var_39;
    wp::float32* var_40;
    wp::float32 var_41;
    const wp::int32 var_42 = 3;
    wp::float32 var_43;
    const wp::int32 var_44 = 2;
    wp::float32 var_45;
    wp::float32 var_46;
    const wp::int32 var_47 = 4;
    wp::float32* var_48;
    wp::float32* var_49;
    wp::float32 var_50;
    const wp::int32 var_51 = 3;
    wp::float32 var_52;
    const wp::int32 var_53 = 2;
    wp::float32 var_54;
    wp::float32 var_55;
    const wp::int32 var_56 = 5;
    wp::float32* var_57;
    wp::float32* var_58;
    wp::float32 var_59;
    const wp::int32 var_60 = 3;
    wp::float32 var_61;
    const wp::int32 var_62 = 2;
    wp::float32 var_63;
    wp::float32 var_64;
    const wp::int32 var_65 = 6;
    wp::float32* var_66;
    wp::float32* var_67;
    wp::float32 var_68;
    const wp::int32 var_69 = 3;
    wp::float32 var_70;
    const wp::int32 var_71 = 2;
    wp::float32 var_72;
    wp::float32 var_73;
    const wp::int32 var_74 = 7;
    wp::float32* var_75;
    wp::float32* var_76;
    wp::float32 var_77;
    const wp::int32 var_78 = 3;
    wp::float32 var_79;
    const wp::int32 var_80 = 2;
    wp::float32 var_81;
    wp::float32 var_82;
    const wp::int32 var_83 = 8;
    wp::float32* var_84;
    wp::float32* var_85;
    wp::float32 var_86;
    const wp::int32 var_87 = 3;
    wp::float32 var_88;
    const wp::int32 var_89 = 2;
    wp::float32 var_90;
    wp::float32 var_91;
    const wp::int32 var_92 = 9;
    wp::float32* var_93;
    wp::float32* var_94;
    wp::float32 var_95;
    const wp::int32 var_96 = 3;
    wp::float32 var_97;
    const wp::int32 var_98 = 2;
    wp::float32 var_99;
    wp::float32 var_100;
    const wp::int32 var_101 = 10;
    wp::float32* var_102;
    wp::float32* var_103;
    wp::float32 var_104;
    const wp::int32 var_105 = 3;
    wp::float32 var_106;
    const wp::int32 var_107 = 2;
    wp::float32 var_108;
    wp::float32 var_109;
    const wp::int32 var_110 = 11;
    wp::float32* var_111;
    wp::float32* var_112;
    wp::float32 var_113;
    const wp::int32 var_114 = 3;
    wp::float32 var_115;
    const wp::int32 var_116 = 2;
    wp::float32 var_117;
    wp::float32 var_118;
    const wp::int32 var_119 = 12;
    wp::float32* var_120;
    wp::float32* var_121;
    wp::float32 var_122;
    const wp::int32 var_123 = 3;
    wp::float32 var_124;
    const wp::int32 var_125 = 2;
    wp::float32 var_126;
    wp::float32 var_127;
    const wp::int32 var_128 = 13;
    wp::float32* var_129;
    wp::float32* var_130;
    wp::float32 var_131;
    const wp::int32 var_132 = 3;
    wp::float32 var_133;
    const wp::int32 var_134 = 2;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32* var_137;
    wp::float32 var_138;
    const wp::int32 var_139 = 2;
    wp::float32 var_140;
    //---------
    // forward
    // def kernel(                                                                            <L 1781>
    // worldid, efcid, dofstart = wp.tid()                                                    <L 1794>
    builtin_tid3d(var_0, var_1, var_2);
    // if efcid >= nefc_in[worldid]:                                                          <L 1796>
    var_3 = wp::address(var_nefc_in, var_0);
    var_6 = wp::load(var_3, var_nefc_in, var_5);
    var_4 = (var_1 >= var_6);
    if (var_4) {
        // return                                                                             <L 1797>
        return;
    }
    // jaref = float(0.0)                                                                     <L 1799>
    var_8 = wp::float(var_7);
    // if wp.static(is_sparse):                                                               <L 1800>
    // if wp.static(dofs_per_thread >= nv):                                                   <L 1813>
    // for i in range(wp.static(min(dofs_per_thread, nv))):                                   <L 1814>
    // jaref += efc_J_in[worldid, efcid, i] * qacc_in[worldid, i]                             <L 1815>
    var_12 = wp::address(var_efc_J_in, var_0, var_1, var_11);
    var_13 = wp::address(var_qacc_in, var_0, var_11);
    var_16 = wp::load(var_12, var_efc_J_in, var_15);
    var_18 = wp::load(var_13, var_qacc_in, var_17);
    var_14 = wp::mul(var_16, var_18);
    var_19 = wp::add(var_8, var_14);
    var_21 = wp::address(var_efc_J_in, var_0, var_1, var_20);
    var_22 = wp::address(var_qacc_in, var_0, var_20);
    var_25 = wp::load(var_21, var_efc_J_in, var_24);
    var_27 = wp::load(var_22, var_qacc_in, var_26);
    var_23 = wp::mul(var_25, var_27);
    var_28 = wp::add(var_19, var_23);
    var_30 = wp::address(var_efc_J_in, var_0, var_1, var_29);
    var_31 = wp::address(var_qacc_in, var_0, var_29);
    var_34 = wp::load(var_30, var_efc_J_in, var_33);
    var_36 = wp::load(var_31, var_qacc_in, var_35);
    var_32 = wp::mul(var_34, var_36);
    var_37 = wp::add(var_28, var_32);
    var_39 = wp::address(var_efc_J_in, var_0, var_1, var_38);
    var_40 = wp::address(var_qacc_in, var_0, var_38);
    var_43 = wp::load(var_39, var_efc_J_in, var_42);
    var_45 = wp::load(var_40, var_qacc_in, var_44);
    var_41 = wp::mul(var_43, var_45);
    var_46 = wp::add(var_37, var_41);
    var_48 = wp::address(var_efc_J_in, var_0, var_1, var_47);
    var_49 = wp::address(var_qacc_in, var_0, var_47);
    var_52 = wp::load(var_48, var_efc_J_in, var_51);
    var_54 = wp::load(var_49, var_qacc_in, var_53);
    var_50 = wp::mul(var_52, var_54);
    var_55 = wp::add(var_46, var_50);
    var_57 = wp::address(var_efc_J_in, var_0, var_1, var_56);
    var_58 = wp::address(var_qacc_in, var_0, var_56);
    var_61 = wp::load(var_57, var_efc_J_in, var_60);
    var_63 = wp::load(var_58, var_qacc_in, var_62);
    var_59 = wp::mul(var_61, var_63);
    var_64 = wp::add(var_55, var_59);
    var_66 = wp::address(var_efc_J_in, var_0, var_1, var_65);
    var_67 = wp::address(var_qacc_in, var_0, var_65);
    var_70 = wp::load(var_66, var_efc_J_in, var_69);
    var_72 = wp::load(var_67, var_qacc_in, var_71);
    var_68 = wp::mul(var_70, var_72);
    var_73 = wp::add(var_64, var_68);
    var_75 = wp::address(var_efc_J_in, var_0, var_1, var_74);
    var_76 = wp::address(var_qacc_in, var_0, var_74);
    var_79 = wp::load(var_75, var_efc_J_in, var_78);
    var_81 = wp::load(var_76, var_qacc_in, var_80);
    var_77 = wp::mul(var_79, var_81);
    var_82 = wp::add(var_73, var_77);
    var_84 = wp::address(var_efc_J_in, var_0, var_1, var_83);
    var_85 = wp::address(var_qacc_in, var_0, var_83);
    var_88 = wp::load(var_84, var_efc_J_in, var_87);
    var_90 = wp::load(var_85, var_qacc_in, var_89);
    var_86 = wp::mul(var_88, var_90);
    var_91 = wp::add(var_82, var_86);
    var_93 = wp::address(var_efc_J_in, var_0, var_1, var_92);
    var_94 = wp::address(var_qacc_in, var_0, var_92);
    var_97 = wp::load(var_93, var_efc_J_in, var_96);
    var_99 = wp::load(var_94, var_qacc_in, var_98);
    var_95 = wp::mul(var_97, var_99);
    var_100 = wp::add(var_91, var_95);
    var_102 = wp::address(var_efc_J_in, var_0, var_1, var_101);
    var_103 = wp::address(var_qacc_in, var_0, var_101);
    var_106 = wp::load(var_102, var_efc_J_in, var_105);
    var_108 = wp::load(var_103, var_qacc_in, var_107);
    var_104 = wp::mul(var_106, var_108);
    var_109 = wp::add(var_100, var_104);
    var_111 = wp::address(var_efc_J_in, var_0, var_1, var_110);
    var_112 = wp::address(var_qacc_in, var_0, var_110);
    var_115 = wp::load(var_111, var_efc_J_in, var_114);
    var_117 = wp::load(var_112, var_qacc_in, var_116);
    var_113 = wp::mul(var_115, var_117);
    var_118 = wp::add(var_109, var_113);
    var_120 = wp::address(var_efc_J_in, var_0, var_1, var_119);
    var_121 = wp::address(var_qacc_in, var_0, var_119);
    var_124 = wp::load(var_120, var_efc_J_in, var_123);
    var_126 = wp::load(var_121, var_qacc_in, var_125);
    var_122 = wp::mul(var_124, var_126);
    var_127 = wp::add(var_118, var_122);
    var_129 = wp::address(var_efc_J_in, var_0, var_1, var_128);
    var_130 = wp::address(var_qacc_in, var_0, var_128);
    var_133 = wp::load(var_129, var_efc_J_in, var_132);
    var_135 = wp::load(var_130, var_qacc_in, var_134);
    var_131 = wp::mul(var_133, var_135);
    var_136 = wp::add(var_127, var_131);
    // ctx_Jaref_out[worldid, efcid] = jaref - efc_aref_in[worldid, efcid]                    <L 1816>
    var_137 = wp::address(var_efc_aref_in, var_0, var_1);
    var_140 = wp::load(var_137, var_efc_aref_in, var_139);
    var_138 = wp::sub(var_136, var_140);
    wp::array_store(var_ctx_Jaref_out, var_0, var_1, var_138);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_forward_tasks(
    wp::launch_bounds_t<3> *dim,
    wp_args__solve_init_jaref_kernel__locals__kernel_9549ab06 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_forward_dispatch(
    wp::launch_bounds_t<3> *dim,
    wp_args__solve_init_jaref_kernel__locals__kernel_9549ab06 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_forward(
    wp::launch_bounds_t<3> *dim,
    wp_args__solve_init_jaref_kernel__locals__kernel_9549ab06 *_wp_args)
{
    _solve_init_jaref_kernel__locals__kernel_9549ab06_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


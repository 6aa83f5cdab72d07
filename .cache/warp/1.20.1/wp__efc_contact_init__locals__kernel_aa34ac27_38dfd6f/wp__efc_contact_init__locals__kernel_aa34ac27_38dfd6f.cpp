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

struct wp_args__efc_contact_init__locals__kernel_71ce0213 {
    wp::array_t<wp::int32> body_weldid;
    wp::array_t<wp::int32> body_dofnum;
    wp::array_t<wp::int32> body_dofadr;
    wp::array_t<wp::int32> dof_parentid;
    wp::array_t<wp::int32> geom_bodyid;
    wp::int32 njmax_in;
    wp::int32 njmax_nnz_in;
    wp::array_t<wp::int32> nacon_in;
    wp::array_t<wp::float32> dist_in;
    wp::array_t<wp::int32> condim_in;
    wp::array_t<wp::float32> includemargin_in;
    wp::array_t<wp::float32> adhesion_in;
    wp::array_t<wp::int32> worldid_in;
    wp::array_t<wp::vec_t<2, wp::int32>> geom_in;
    wp::array_t<wp::int32> type_in;
    wp::array_t<wp::int32> nefc_out;
    wp::array_t<wp::int32> contact_efc_address_out;
    wp::array_t<wp::int32> efc_id_out;
    wp::array_t<wp::int32> efc_jtdaj_adr_out;
    wp::array_t<wp::int32> efc_jtdaj_nrow_out;
    wp::array_t<wp::int32> efc_jtdaj_nblock_out;
    wp::array_t<wp::int32> efc_J_rownnz_out;
    wp::array_t<wp::int32> efc_J_rowadr_out;
    wp::array_t<wp::float32> efc_Jqvel_out;
    wp::array_t<wp::int32> efc_nnz_out;
};


template <bool wp_linear_contiguous>
static void _efc_contact_init__locals__kernel_71ce0213_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__efc_contact_init__locals__kernel_71ce0213 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_weldid = _wp_args->body_weldid;
    wp::array_t<wp::int32> var_body_dofnum = _wp_args->body_dofnum;
    wp::array_t<wp::int32> var_body_dofadr = _wp_args->body_dofadr;
    wp::array_t<wp::int32> var_dof_parentid = _wp_args->dof_parentid;
    wp::array_t<wp::int32> var_geom_bodyid = _wp_args->geom_bodyid;
    wp::int32 var_njmax_in = _wp_args->njmax_in;
    wp::int32 var_njmax_nnz_in = _wp_args->njmax_nnz_in;
    wp::array_t<wp::int32> var_nacon_in = _wp_args->nacon_in;
    wp::array_t<wp::float32> var_dist_in = _wp_args->dist_in;
    wp::array_t<wp::int32> var_condim_in = _wp_args->condim_in;
    wp::array_t<wp::float32> var_includemargin_in = _wp_args->includemargin_in;
    wp::array_t<wp::float32> var_adhesion_in = _wp_args->adhesion_in;
    wp::array_t<wp::int32> var_worldid_in = _wp_args->worldid_in;
    wp::array_t<wp::vec_t<2, wp::int32>> var_geom_in = _wp_args->geom_in;
    wp::array_t<wp::int32> var_type_in = _wp_args->type_in;
    wp::array_t<wp::int32> var_nefc_out = _wp_args->nefc_out;
    wp::array_t<wp::int32> var_contact_efc_address_out = _wp_args->contact_efc_address_out;
    wp::array_t<wp::int32> var_efc_id_out = _wp_args->efc_id_out;
    wp::array_t<wp::int32> var_efc_jtdaj_adr_out = _wp_args->efc_jtdaj_adr_out;
    wp::array_t<wp::int32> var_efc_jtdaj_nrow_out = _wp_args->efc_jtdaj_nrow_out;
    wp::array_t<wp::int32> var_efc_jtdaj_nblock_out = _wp_args->efc_jtdaj_nblock_out;
    wp::array_t<wp::int32> var_efc_J_rownnz_out = _wp_args->efc_J_rownnz_out;
    wp::array_t<wp::int32> var_efc_J_rowadr_out = _wp_args->efc_J_rowadr_out;
    wp::array_t<wp::float32> var_efc_Jqvel_out = _wp_args->efc_Jqvel_out;
    wp::array_t<wp::int32> var_efc_nnz_out = _wp_args->efc_nnz_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    const wp::int32 var_7 = 1;
    wp::int32 var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    bool var_11;
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::float32* var_16;
    wp::float32 var_17;
    const wp::int32 var_18 = 1;
    wp::float32 var_19;
    wp::float32* var_20;
    wp::float32 var_21;
    const wp::int32 var_22 = 1;
    wp::float32 var_23;
    const bool var_24 = false;
    const wp::float32 var_25 = 0.0;
    bool var_26;
    bool var_27;
    const bool var_28 = false;
    const wp::int32 var_29 = 1;
    bool var_30;
    const wp::int32 var_31 = 1;
    const wp::int32 var_32 = 2;
    const wp::int32 var_33 = 1;
    wp::int32 var_34;
    wp::int32 var_35;
    wp::int32 var_36;
    wp::int32* var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    wp::int32 var_40;
    const wp::int32 var_41 = 0;
    wp::int32 var_42;
    const wp::int32 var_43 = 0;
    wp::int32 var_44;
    const bool var_45 = false;
    wp::int32 var_46;
    wp::range_t var_47;
    wp::int32 var_48;
    wp::int32 var_49;
    bool var_50;
    const wp::int32 var_51 = -1;
    const bool var_52 = false;
    const bool var_53 = false;
    const bool var_54 = false;
    //---------
    // forward
    // def kernel(                                                                            <L 2592>
    // conid = wp.tid()                                                                       <L 2624>
    var_0 = builtin_tid1d();
    // if conid >= nacon_in[0]:                                                               <L 2626>
    var_2 = wp::address(var_nacon_in, var_1);
    var_5 = wp::load(var_2, var_nacon_in, var_4);
    var_3 = (var_0 >= var_5);
    if (var_3) {
        // return                                                                             <L 2627>
        return;
    }
    // if not (type_in[conid] & ContactType.CONSTRAINT):                                      <L 2629>
    var_6 = wp::address(var_type_in, var_0);
    var_10 = wp::load(var_6, var_type_in, var_9);
    var_8 = wp::bit_and(var_10, var_7);
    var_11 = wp::unot(var_8);
    if (var_11) {
        // return                                                                             <L 2630>
        return;
    }
    // condim = condim_in[conid]                                                              <L 2632>
    var_12 = wp::address(var_condim_in, var_0);
    var_15 = wp::load(var_12, var_condim_in, var_14);
    var_13 = wp::copy(var_15);
    // includemargin = includemargin_in[conid]                                                <L 2634>
    var_16 = wp::address(var_includemargin_in, var_0);
    var_19 = wp::load(var_16, var_includemargin_in, var_18);
    var_17 = wp::copy(var_19);
    // pos = dist_in[conid] - includemargin                                                   <L 2635>
    var_20 = wp::address(var_dist_in, var_0);
    var_23 = wp::load(var_20, var_dist_in, var_22);
    var_21 = wp::sub(var_23, var_17);
    // if wp.static(flg_adhesion):                                                            <L 2636>
    // active = pos < 0.0                                                                     <L 2639>
    var_26 = (var_21 < var_25);
    // if not active:                                                                         <L 2641>
    var_27 = wp::unot(var_26);
    if (var_27) {
        // return                                                                             <L 2642>
        return;
    }
    // if wp.static(IS_ELLIPTIC):                                                             <L 2644>
    // if condim == 1:                                                                        <L 2647>
    var_30 = (var_13 == var_29);
    if (var_30) {
        // ndim = 1                                                                           <L 2648>
    }
    else {
        // ndim = 2 * (condim - 1)                                                            <L 2650>
        var_34 = wp::sub(var_13, var_33);
        var_35 = wp::mul(var_32, var_34);
    }
    var_36 = wp::where(var_30, var_31, var_35);
    // worldid = worldid_in[conid]                                                            <L 2652>
    var_37 = wp::address(var_worldid_in, var_0);
    var_40 = wp::load(var_37, var_worldid_in, var_39);
    var_38 = wp::copy(var_40);
    // rownnz = int(0)                                                                        <L 2654>
    var_42 = wp::int(var_41);
    // rowadr = int(0)                                                                        <L 2655>
    var_44 = wp::int(var_43);
    // if wp.static(IS_SPARSE):                                                               <L 2656>
    // base_efcid = wp.atomic_add(nefc_out, worldid, ndim)  # kernel_analyzer: ignore[atomic]       <L 2683>
    var_46 = wp::atomic_add(var_nefc_out, var_38, var_36);
    // for dim in range(ndim):                                                                <L 2684>
    var_47 = wp::range(var_36);
    start_for_3:;
        if (iter_cmp(var_47) == 0) goto end_for_3;
        var_48 = wp::iter_next(var_47);
        // efcid = base_efcid + dim                                                           <L 2685>
        var_49 = wp::add(var_46, var_48);
        // if efcid >= njmax_in:                                                              <L 2686>
        var_50 = (var_49 >= var_njmax_in);
        if (var_50) {
            // contact_efc_address_out[conid, dim] = -1                                       <L 2687>
            wp::array_store(var_contact_efc_address_out, var_0, var_48, var_51);
        }
        else {
            // contact_efc_address_out[conid, dim] = efcid                                    <L 2689>
            wp::array_store(var_contact_efc_address_out, var_0, var_48, var_49);
            // efc_id_out[worldid, efcid] = conid                                             <L 2691>
            wp::array_store(var_efc_id_out, var_38, var_49, var_0);
            // if wp.static(IS_SPARSE):                                                       <L 2692>
        }
        goto start_for_3;
    end_for_3:;
    // if wp.static(is_sparse and newton):                                                    <L 2696>
    // if wp.static(IS_SPARSE):                                                               <L 2702>
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _efc_contact_init__locals__kernel_71ce0213_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__efc_contact_init__locals__kernel_71ce0213 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _efc_contact_init__locals__kernel_71ce0213_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _efc_contact_init__locals__kernel_71ce0213_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _efc_contact_init__locals__kernel_71ce0213_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__efc_contact_init__locals__kernel_71ce0213 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _efc_contact_init__locals__kernel_71ce0213_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _efc_contact_init__locals__kernel_71ce0213_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__efc_contact_init__locals__kernel_71ce0213 *_wp_args)
{
    _efc_contact_init__locals__kernel_71ce0213_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


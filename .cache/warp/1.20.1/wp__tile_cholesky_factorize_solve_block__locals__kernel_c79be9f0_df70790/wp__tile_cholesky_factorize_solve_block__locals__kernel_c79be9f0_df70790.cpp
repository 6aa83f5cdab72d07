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

struct wp_args__tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76 {
    wp::array_t<wp::int32> qLD_block_adr;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::int32> block_elemid;
    wp::array_t<wp::int32> block_dof;
    wp::array_t<wp::float32> y;
    wp::array_t<wp::float32> x;
    wp::array_t<wp::float32> L_out;
};


template <bool wp_linear_contiguous>
static void _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_qLD_block_adr = _wp_args->qLD_block_adr;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::int32> var_block_elemid = _wp_args->block_elemid;
    wp::array_t<wp::int32> var_block_dof = _wp_args->block_dof;
    wp::array_t<wp::float32> var_y = _wp_args->y;
    wp::array_t<wp::float32> var_x = _wp_args->x;
    wp::array_t<wp::float32> var_L_out = _wp_args->L_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::int32 var_6 = 196;
    wp::tuple_t<wp::int32> var_7;
    wp::int32 var_8;
    wp::tuple_t<wp::int32> var_9;
    const wp::str var_10 = "shared";
    wp::tile_shared_t<wp::int32,wp::tile_layout_strided_t<wp::tile_shape_t<196>, wp::tile_stride_t<1>>, true> var_11 = wp::tile_alloc_empty<wp::int32,wp::tile_shape_t<196>,wp::tile_stride_t<1>,false>();
    wp::array_t<wp::float32> var_12;
    wp::tuple_t<wp::int32> var_13;
    const wp::str var_14 = "shared";
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<196>, wp::tile_stride_t<1>>, true> var_15 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<196>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_16 = 0;
    const wp::int32 var_17 = 0;
    const wp::int32 var_18 = 14;
    wp::tuple_t<wp::int32, wp::int32> var_19;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14,14>, wp::tile_stride_t<14,1>>, false> var_20 = nullptr;
    const wp::str var_21 = "upper";
    const wp::int32 var_22 = 0;
    wp::array_t<wp::float32> var_23;
    wp::tuple_t<wp::int32> var_24;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<196>, wp::tile_stride_t<1>>, false> var_25 = nullptr;
    wp::int32* var_26;
    wp::tuple_t<wp::int32> var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::array_t<wp::float32> var_32;
    wp::tuple_t<wp::int32> var_33;
    wp::tuple_t<wp::int32> var_34;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14>, wp::tile_stride_t<1>>, true> var_35 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<14>,wp::tile_stride_t<1>,false>();
    const wp::str var_36 = "upper";
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14>, wp::tile_stride_t<1>>, true> var_37 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<14>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_38 = 0;
    wp::array_t<wp::float32> var_39;
    wp::tuple_t<wp::int32> var_40;
    //---------
    // forward
    // def kernel(                                                                            <L 4249>
    // worldid, blk = wp.tid()                                                                <L 4262>
    builtin_tid2d(var_0, var_1);
    // start = block_dof[blk]                                                                 <L 4263>
    var_2 = wp::address(var_block_dof, var_1);
    var_5 = wp::load(var_2, var_block_dof, var_4);
    var_3 = wp::copy(var_5);
    // idx = wp.tile_load(block_elemid, shape=(block_area,), offset=(blk * block_area,), storage="shared")       <L 4266>
    var_7 = wp::tuple(var_6);
    var_8 = wp::mul(var_1, var_6);
    var_9 = wp::tuple(var_8);
    var_11 = wp::tile_load<wp::int32, true, false, 196>(var_block_elemid, var_8);
    // block = wp.tile_load_indexed(M_in[worldid], idx, shape=(block_area,), storage="shared")       <L 4267>
    var_12 = wp::view(var_M_in, var_0);
    var_13 = wp::tuple(var_6);
    var_15 = wp::tile_load_indexed<196>(var_12, var_11, var_16, var_17);
    // L = wp.tile_reshape(block, (block_size, block_size))                                   <L 4269>
    var_19 = wp::tuple(var_18, var_18);
    var_20 = wp::tile_reshape<wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14,14>, wp::tile_stride_t<14,1>>, false>>(var_15);
    // wp.tile_cholesky_inplace(L, fill_mode="upper")                                         <L 4270>
    wp::tile_cholesky_inplace<true, true>(var_22, var_20);
    // wp.tile_store(L_out[worldid], wp.tile_reshape(L, (block_area,)), offset=(qLD_block_adr[start],))       <L 4271>
    var_23 = wp::view(var_L_out, var_0);
    var_24 = wp::tuple(var_6);
    var_25 = wp::tile_reshape<wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<196>, wp::tile_stride_t<1>>, false>>(var_20);
    var_26 = wp::address(var_qLD_block_adr, var_3);
    var_29 = wp::load(var_26, var_qLD_block_adr, var_28);
    var_27 = wp::tuple(var_29);
    var_31 = wp::load(var_26, var_qLD_block_adr, var_30);
    wp::tile_store<wp::float32, true, false>(var_23, var_31, var_25);
    // rhs = wp.tile_load(y[worldid], shape=(block_size,), offset=(start,))                   <L 4273>
    var_32 = wp::view(var_y, var_0);
    var_33 = wp::tuple(var_18);
    var_34 = wp::tuple(var_3);
    var_35 = wp::tile_load<wp::float32, true, false, 14>(var_32, var_3);
    // sol = wp.tile_cholesky_solve(L, rhs, fill_mode="upper")                                <L 4274>
    var_37 = wp::tile_cholesky_solve<true>(var_38, var_20, var_35, var_37);
    // wp.tile_store(x[worldid], sol, offset=(start,))                                        <L 4275>
    var_39 = wp::view(var_x, var_0);
    var_40 = wp::tuple(var_3);
    wp::tile_store<wp::float32, true, false>(var_39, var_3, var_37);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76 *_wp_args)
{
    _tile_cholesky_factorize_solve_block__locals__kernel_fd0cee76_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C


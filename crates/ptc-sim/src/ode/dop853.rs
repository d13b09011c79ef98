//! The Dormand–Prince 8(5,3) tableau (as in Hairer's `DOP853`), one trial
//! step, its error estimate and its 7th-order dense output.
//!
//! Source of the coefficients and of the algorithm: E. Hairer and G. Wanner,
//! `dop853.f` (the Fortran code accompanying Hairer, Nørsett, Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., §II.5 and §II.10),
//! after Dormand and Prince, *A reconsideration of some embedded Runge–Kutta
//! formulae*, J. Comput. Appl. Math. 15 (1986).
//!
//! Stages 1–12 give the 8th-order solution `y_new = y + h·Σ bᵢ kᵢ`; stage
//! 13 is `f(t + h, y_new)` (FSAL, the next step's `k₁`); stages 14–16 are
//! needed only by the dense output. The error estimate combines a 5th-order
//! (`e₅ = h·Σ erᵢ kᵢ`) and a 3rd-order (`e₃ = h·(Σ bᵢ kᵢ − bhh₁k₁ − bhh₂k₉ −
//! bhh₃k₁₂)`) embedded solution:
//!
//! `err = |h| · E₅ / sqrt(N · (E₅ + 0.01·E₃))`, `E_q = Σᵢ (e_qᵢ / (h·skᵢ))²`,
//! `skᵢ = atolᵢ + rtolᵢ·max(|yᵢ|, |y_newᵢ|)`,
//!
//! which behaves as `O(h⁸)` and is the error norm of the step controller
//! (with exponent `1/8`).

// The coefficients keep all the digits of Hairer's code (rounded to the
// nearest f64 by the compiler), so they can be checked against it.
#![allow(clippy::excessive_precision)]

use nalgebra::SVector;

use super::stats::Stats;
use super::OdeSystem;

pub(crate) const C2: f64 = 0.526_001_519_587_677_318_785_587_544_488e-1;
pub(crate) const C3: f64 = 0.789_002_279_381_515_978_178_381_316_732e-1;
pub(crate) const C4: f64 = 0.118_350_341_907_227_396_726_757_197_510;
pub(crate) const C5: f64 = 0.281_649_658_092_772_603_273_242_802_490;
pub(crate) const C6: f64 = 0.333_333_333_333_333_333_333_333_333_333;
pub(crate) const C7: f64 = 0.25;
pub(crate) const C8: f64 = 0.307_692_307_692_307_692_307_692_307_692;
pub(crate) const C9: f64 = 0.651_282_051_282_051_282_051_282_051_282;
pub(crate) const C10: f64 = 0.6;
pub(crate) const C11: f64 = 0.857_142_857_142_857_142_857_142_857_142;
pub(crate) const C14: f64 = 0.1;
pub(crate) const C15: f64 = 0.2;
pub(crate) const C16: f64 = 0.777_777_777_777_777_777_777_777_777_778;

pub(crate) const B1: f64 = 5.429_373_411_656_876_223_805_357_663_63e-2;
pub(crate) const B6: f64 = 4.450_312_892_752_408_881_441_139_505_66;
pub(crate) const B7: f64 = 1.891_517_899_314_500_383_042_815_990_44;
pub(crate) const B8: f64 = -5.801_203_960_010_584_781_467_211_422_7;
pub(crate) const B9: f64 = 3.111_643_669_578_198_944_089_160_623_7e-1;
pub(crate) const B10: f64 = -1.521_609_496_625_160_785_561_788_068_05e-1;
pub(crate) const B11: f64 = 2.013_654_008_040_303_483_747_765_375_01e-1;
pub(crate) const B12: f64 = 4.471_061_572_777_259_051_768_855_690_43e-2;

pub(crate) const BHH1: f64 = 0.244_094_488_188_976_377_952_755_905_512;
pub(crate) const BHH2: f64 = 0.733_846_688_281_611_857_341_361_741_547;
pub(crate) const BHH3: f64 = 0.220_588_235_294_117_647_058_823_529_412e-1;

pub(crate) const ER1: f64 = 0.131_200_449_941_948_807_325_010_299_6e-1;
pub(crate) const ER6: f64 = -0.122_515_644_637_620_444_072_056_975_3e1;
pub(crate) const ER7: f64 = -0.495_758_949_657_250_191_521_407_995_2;
pub(crate) const ER8: f64 = 0.166_437_718_245_498_653_696_153_041_5e1;
pub(crate) const ER9: f64 = -0.350_328_848_749_973_681_688_648_729_0;
pub(crate) const ER10: f64 = 0.334_179_118_713_017_479_029_731_884_1;
pub(crate) const ER11: f64 = 0.819_232_064_851_157_124_657_074_261_3e-1;
pub(crate) const ER12: f64 = -0.223_553_078_638_862_952_588_442_784_5e-1;

pub(crate) const A21: f64 = 5.260_015_195_876_773_187_855_875_444_88e-2;
pub(crate) const A31: f64 = 1.972_505_698_453_789_945_445_953_291_83e-2;
pub(crate) const A32: f64 = 5.917_517_095_361_369_836_337_859_875_49e-2;
pub(crate) const A41: f64 = 2.958_758_547_680_684_918_168_929_937_75e-2;
pub(crate) const A43: f64 = 8.876_275_643_042_054_754_506_789_813_24e-2;
pub(crate) const A51: f64 = 2.413_651_341_592_666_855_023_697_986_65e-1;
pub(crate) const A53: f64 = -8.845_494_793_282_860_853_448_649_627_17e-1;
pub(crate) const A54: f64 = 9.248_340_032_617_920_031_157_379_665_43e-1;
pub(crate) const A61: f64 = 3.703_703_703_703_703_703_703_703_703_7e-2;
pub(crate) const A64: f64 = 1.708_286_087_294_738_712_796_048_821_73e-1;
pub(crate) const A65: f64 = 1.254_676_875_668_224_250_166_918_141_23e-1;
pub(crate) const A71: f64 = 3.710_937_5e-2;
pub(crate) const A74: f64 = 1.702_522_110_195_440_393_149_780_602_72e-1;
pub(crate) const A75: f64 = 6.021_653_898_045_596_068_502_193_972_83e-2;
pub(crate) const A76: f64 = -1.757_812_5e-2;
pub(crate) const A81: f64 = 3.709_200_011_850_479_271_087_793_198_36e-2;
pub(crate) const A84: f64 = 1.703_839_257_122_399_938_102_140_547_05e-1;
pub(crate) const A85: f64 = 1.072_620_304_463_732_846_518_091_991_68e-1;
pub(crate) const A86: f64 = -1.531_943_774_862_440_175_279_361_582_36e-2;
pub(crate) const A87: f64 = 8.273_789_163_814_022_887_584_737_660_02e-3;
pub(crate) const A91: f64 = 6.241_109_587_160_757_171_144_295_778_12e-1;
pub(crate) const A94: f64 = -3.360_892_629_446_941_294_068_571_098_25;
pub(crate) const A95: f64 = -8.682_193_468_417_260_068_181_898_914_53e-1;
pub(crate) const A96: f64 = 2.759_209_969_944_670_830_494_156_007_97e1;
pub(crate) const A97: f64 = 2.015_406_755_047_789_340_861_867_889_79e1;
pub(crate) const A98: f64 = -4.348_988_418_106_995_884_773_662_551_44e1;
pub(crate) const A101: f64 = 4.776_625_364_382_643_658_904_339_085_27e-1;
pub(crate) const A104: f64 = -2.488_114_619_971_667_641_926_425_864_68;
pub(crate) const A105: f64 = -5.902_908_268_368_429_963_714_464_757_43e-1;
pub(crate) const A106: f64 = 2.123_005_144_818_119_423_472_889_498_97e1;
pub(crate) const A107: f64 = 1.527_923_363_288_242_358_325_969_229_38e1;
pub(crate) const A108: f64 = -3.328_821_096_898_486_291_944_532_655_87e1;
pub(crate) const A109: f64 = -2.033_120_170_850_862_613_582_229_285_93e-2;
pub(crate) const A111: f64 = -9.371_424_300_859_873_257_170_402_165_8e-1;
pub(crate) const A114: f64 = 5.186_372_428_844_063_708_300_238_532_09;
pub(crate) const A115: f64 = 1.091_437_348_996_729_578_185_002_546_54;
pub(crate) const A116: f64 = -8.149_787_010_746_926_125_139_972_673_57;
pub(crate) const A117: f64 = -1.852_006_565_999_695_986_415_661_807_01e1;
pub(crate) const A118: f64 = 2.273_948_709_935_050_428_189_700_567_34e1;
pub(crate) const A119: f64 = 2.493_605_552_679_652_389_870_893_967_62;
pub(crate) const A1110: f64 = -3.046_764_471_898_219_500_382_366_902_2;
pub(crate) const A121: f64 = 2.273_310_147_516_538_207_923_597_684_49;
pub(crate) const A124: f64 = -1.053_449_546_673_725_019_840_666_898_79e1;
pub(crate) const A125: f64 = -2.000_872_058_224_862_499_096_757_184_44;
pub(crate) const A126: f64 = -1.795_893_186_311_879_891_727_659_505_34e1;
pub(crate) const A127: f64 = 2.794_888_452_941_996_005_084_998_088_37e1;
pub(crate) const A128: f64 = -2.858_998_277_135_023_694_740_655_086_74;
pub(crate) const A129: f64 = -8.872_856_933_530_629_544_335_492_892_58;
pub(crate) const A1210: f64 = 1.236_056_717_579_430_306_472_662_015_28e1;
pub(crate) const A1211: f64 = 6.433_927_460_157_635_303_559_704_840_46e-1;

pub(crate) const A141: f64 = 5.616_750_228_304_795_233_929_092_196_81e-2;
pub(crate) const A147: f64 = 2.535_002_102_166_248_110_887_947_653_33e-1;
pub(crate) const A148: f64 = -2.462_390_374_708_024_899_174_414_754_41e-1;
pub(crate) const A149: f64 = -1.241_914_232_638_163_604_690_101_406_26e-1;
pub(crate) const A1410: f64 = 1.532_917_982_787_656_973_120_632_268_5e-1;
pub(crate) const A1411: f64 = 8.201_052_295_634_689_884_916_666_020_57e-3;
pub(crate) const A1412: f64 = 7.567_897_660_545_699_761_386_035_895_84e-3;
pub(crate) const A1413: f64 = -8.298e-3;
pub(crate) const A151: f64 = 3.183_464_816_350_214_050_607_684_732_61e-2;
pub(crate) const A156: f64 = 2.830_090_967_236_677_552_883_229_614_02e-2;
pub(crate) const A157: f64 = 5.354_198_830_743_856_762_237_973_843_72e-2;
pub(crate) const A158: f64 = -5.492_374_857_139_098_846_465_693_403_06e-2;
pub(crate) const A1511: f64 = -1.083_473_286_972_493_228_585_093_169_94e-4;
pub(crate) const A1512: f64 = 3.825_710_908_356_584_129_549_201_923_23e-4;
pub(crate) const A1513: f64 = -3.404_650_086_874_045_608_029_771_144_92e-4;
pub(crate) const A1514: f64 = 1.413_124_436_746_325_002_780_746_183_66e-1;
pub(crate) const A161: f64 = -4.288_963_015_837_919_234_085_735_386_92e-1;
pub(crate) const A166: f64 = -4.697_621_415_361_163_843_144_494_472_06;
pub(crate) const A167: f64 = 7.683_421_196_062_599_041_842_409_538_78;
pub(crate) const A168: f64 = 4.068_989_818_397_110_079_702_135_543_31;
pub(crate) const A169: f64 = 3.567_271_874_552_811_092_706_695_430_21e-1;
pub(crate) const A1613: f64 = -1.399_024_165_159_014_621_294_180_097_34e-3;
pub(crate) const A1614: f64 = 2.947_514_789_152_772_338_955_627_214_9;
pub(crate) const A1615: f64 = -9.150_958_472_179_870_010_818_701_871_38;

/// Dense-output weights: row `j` (`j = 4 … 7`) gives the coefficient
/// `h·Σᵢ dⱼᵢ kᵢ` over the stages `i = 1, 6, 7, …, 16`.
pub(crate) const D4: [f64; 12] = [
    -0.842_893_827_610_901_286_513_534_911_42e1,
    0.566_714_953_519_377_769_625_317_835_90,
    -0.306_894_994_594_989_169_127_973_047_27e1,
    0.238_466_765_651_206_982_877_281_496_80e1,
    0.211_703_458_244_502_827_671_551_499_46e1,
    -0.871_391_583_777_972_992_067_899_074_90,
    0.224_043_743_026_078_827_585_417_716_50e1,
    0.631_578_778_769_468_818_155_702_492_90,
    -0.889_903_364_513_333_108_206_981_174_00e-1,
    0.181_485_055_208_547_272_566_564_049_62e2,
    -0.919_463_239_247_835_540_004_519_844_36e1,
    -0.443_603_638_759_489_396_643_105_720_00e1,
];
pub(crate) const D5: [f64; 12] = [
    0.104_275_086_425_791_346_034_131_510_09e2,
    0.242_283_491_775_258_182_884_301_753_19e3,
    0.165_200_451_717_270_281_985_053_948_87e3,
    -0.374_546_754_722_690_202_795_183_121_52e3,
    -0.221_136_668_531_253_060_362_709_385_78e2,
    0.773_343_266_847_226_383_896_038_988_08e1,
    -0.306_740_847_310_893_981_820_612_136_26e2,
    -0.933_213_052_643_022_787_295_672_217_06e1,
    0.156_972_381_217_708_438_861_310_910_75e2,
    -0.311_394_032_195_651_776_772_828_504_11e2,
    -0.935_292_435_884_447_838_657_138_626_64e1,
    0.358_168_414_863_940_837_524_658_985_40e2,
];
pub(crate) const D6: [f64; 12] = [
    0.199_850_532_420_024_338_209_876_536_17e2,
    -0.387_037_308_749_351_765_551_059_017_42e3,
    -0.189_178_138_195_167_568_828_308_383_28e3,
    0.527_808_159_205_423_649_005_610_166_86e3,
    -0.115_739_025_399_596_301_261_418_711_34e2,
    0.688_123_269_469_630_001_696_669_226_61e1,
    -0.100_060_509_669_108_384_031_838_609_80e1,
    0.777_713_779_805_344_320_928_692_657_40,
    -0.277_820_575_235_350_840_659_320_043_39e1,
    -0.601_966_952_312_641_207_582_673_808_46e2,
    0.843_204_055_066_771_610_181_599_037_84e2,
    0.119_922_911_361_827_893_280_351_300_30e2,
];
pub(crate) const D7: [f64; 12] = [
    -0.256_939_334_627_037_490_033_125_861_29e2,
    -0.154_189_748_690_236_433_740_539_936_27e3,
    -0.231_529_379_176_045_495_675_360_391_09e3,
    0.357_639_117_910_614_123_782_853_499_10e3,
    0.934_053_241_836_243_100_039_076_917_04e2,
    -0.374_583_231_364_516_331_568_751_393_51e2,
    0.104_099_649_508_962_300_451_472_461_84e3,
    0.298_402_934_266_605_031_233_443_635_79e2,
    -0.435_334_565_900_111_437_544_321_750_58e2,
    0.963_245_539_591_882_829_483_949_506_00e2,
    -0.391_772_616_756_154_391_652_314_861_72e2,
    -0.149_726_836_257_985_625_814_221_252_76e3,
];

/// The stages of an accepted step that its dense output needs
/// (`k₁` and `k₆ … k₁₃`; `k₂ … k₅` do not enter it).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Stages<const N: usize> {
    pub(crate) t: f64,
    pub(crate) h: f64,
    pub(crate) y: SVector<f64, N>,
    pub(crate) k1: SVector<f64, N>,
    /// `k₆ … k₁₂`.
    pub(crate) k6_12: [SVector<f64, N>; 7],
    /// `k₁₃ = f(t_new, y_new)`.
    pub(crate) k13: SVector<f64, N>,
}

/// Result of one trial step (without the FSAL stage `k₁₃`, which is
/// evaluated only once the step is accepted).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Trial<const N: usize> {
    /// 8th-order solution at `t_new`.
    pub(crate) y_new: SVector<f64, N>,
    /// `Σ bᵢ kᵢ = (y_new − y)/h`.
    pub(crate) bsum: SVector<f64, N>,
    /// `k₆ … k₁₂`.
    pub(crate) k6_12: [SVector<f64, N>; 7],
    /// The argument of the 12th stage (`k₁₂ = f(t_new, y₁₂)`).
    pub(crate) y12: SVector<f64, N>,
}

/// Hairer's stiffness estimate of an accepted step,
/// `h·λ ≈ |h|·‖k₁₃ − k₁₂‖ / ‖y_new − y₁₂‖` (both stages are at `t_new`, so
/// this is `h` times a Rayleigh-quotient estimate of the dominant
/// eigenvalue of `∂f/∂y`); `None` if `y_new = y₁₂`. DOP853's stability
/// region reaches about `|hλ| = 6.1` on the negative real axis: a step that
/// keeps sitting there is limited by stability, not accuracy.
pub(crate) fn stiffness_ratio<const N: usize>(
    h: f64,
    trial: &Trial<N>,
    k13: &SVector<f64, N>,
) -> Option<f64> {
    let [.., k12] = &trial.k6_12;
    let num = (k13 - k12).norm_squared();
    let den = (trial.y_new - trial.y12).norm_squared();
    (den > 0.0).then(|| h.abs() * (num / den).sqrt())
}

/// `|hλ|` above which a DOP853 step counts as stability-limited (Hairer's
/// `dop853.f`: 6.1).
pub(crate) const STIFF_H_LAMBDA: f64 = 6.1;

/// Consecutive-ish stiff steps after which the problem counts as stiff
/// (Hairer: 15 stiff steps with fewer than 6 non-stiff ones between them).
pub(crate) const STIFF_STEPS: u32 = 15;

/// Non-stiff steps in a row that clear the stiff count (Hairer: 6).
pub(crate) const NON_STIFF_STEPS: u32 = 6;

/// One DOP853 trial step of size `h` from `(t, y)` with `k1 = f(t, y)`; the
/// 12th stage is evaluated at exactly `t_new`. Costs 11 evaluations.
pub(crate) fn trial_step<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    t_new: f64,
    stats: &mut Stats,
) -> Trial<N> {
    let k2 = sys.rhs(t + C2 * h, &(y + k1 * (h * A21)));
    let k3 = sys.rhs(t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
    let k4 = sys.rhs(t + C4 * h, &(y + (k1 * A41 + k3 * A43) * h));
    let k5 = sys.rhs(t + C5 * h, &(y + (k1 * A51 + k3 * A53 + k4 * A54) * h));
    let k6 = sys.rhs(t + C6 * h, &(y + (k1 * A61 + k4 * A64 + k5 * A65) * h));
    let k7 = sys.rhs(
        t + C7 * h,
        &(y + (k1 * A71 + k4 * A74 + k5 * A75 + k6 * A76) * h),
    );
    let k8 = sys.rhs(
        t + C8 * h,
        &(y + (k1 * A81 + k4 * A84 + k5 * A85 + k6 * A86 + k7 * A87) * h),
    );
    let k9 = sys.rhs(
        t + C9 * h,
        &(y + (k1 * A91 + k4 * A94 + k5 * A95 + k6 * A96 + k7 * A97 + k8 * A98) * h),
    );
    let k10 = sys.rhs(
        t + C10 * h,
        &(y + (k1 * A101 + k4 * A104 + k5 * A105 + k6 * A106 + k7 * A107 + k8 * A108 + k9 * A109)
            * h),
    );
    let k11 = sys.rhs(
        t + C11 * h,
        &(y + (k1 * A111
            + k4 * A114
            + k5 * A115
            + k6 * A116
            + k7 * A117
            + k8 * A118
            + k9 * A119
            + k10 * A1110)
            * h),
    );
    let y12 = y
        + (k1 * A121
            + k4 * A124
            + k5 * A125
            + k6 * A126
            + k7 * A127
            + k8 * A128
            + k9 * A129
            + k10 * A1210
            + k11 * A1211)
            * h;
    let k12 = sys.rhs(t_new, &y12);
    stats.rhs_evals = stats.rhs_evals.saturating_add(11);
    let bsum = k1 * B1 + k6 * B6 + k7 * B7 + k8 * B8 + k9 * B9 + k10 * B10 + k11 * B11 + k12 * B12;
    Trial {
        y_new: y + bsum * h,
        bsum,
        k6_12: [k6, k7, k8, k9, k10, k11, k12],
        y12,
    }
}

/// The error norm of a trial step (module docs), from `k1`, the trial and
/// the tolerances. `+∞` if a scale is zero with a nonzero error; a zero
/// denominator (both estimates zero) gives 0.
pub(crate) fn error_norm<const N: usize>(
    h: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    trial: &Trial<N>,
    atol: &SVector<f64, N>,
    rtol: &SVector<f64, N>,
) -> f64 {
    if N == 0 {
        return 0.0;
    }
    let [k6, k7, k8, k9, k10, k11, k12] = &trial.k6_12;
    let e5 =
        k1 * ER1 + k6 * ER6 + k7 * ER7 + k8 * ER8 + k9 * ER9 + k10 * ER10 + k11 * ER11 + k12 * ER12;
    let e3 = trial.bsum - k1 * BHH1 - k9 * BHH2 - k12 * BHH3;
    let ratio = |e: f64, sk: f64| {
        if sk > 0.0 {
            e / sk
        } else if e == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    };
    let (mut err5, mut err3) = (0.0, 0.0);
    for i in 0..N {
        let (Some(a), Some(b), Some(at), Some(rt), Some(x5), Some(x3)) = (
            y.get(i),
            trial.y_new.get(i),
            atol.get(i),
            rtol.get(i),
            e5.get(i),
            e3.get(i),
        ) else {
            continue;
        };
        let sk = at + rt * a.abs().max(b.abs());
        err5 += ratio(*x5, sk).powi(2);
        err3 += ratio(*x3, sk).powi(2);
    }
    let mut deno = err5 + 0.01 * err3;
    if deno <= 0.0 {
        deno = 1.0;
    }
    h.abs() * err5 * (1.0 / (N as f64 * deno)).sqrt()
}

/// The four coefficients `r₅ … r₈` of the 7th-order dense output
/// ([`DenseOutput`](super::DenseOutput)), `rⱼ = h·Σᵢ dⱼᵢ kᵢ`, after
/// evaluating the three extra stages `k₁₄ … k₁₆`. Costs 3 evaluations.
pub(crate) fn dense_coefficients<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    s: &Stages<N>,
    stats: &mut Stats,
) -> [SVector<f64, N>; 4] {
    let (t, h, y, k1, k13) = (s.t, s.h, &s.y, &s.k1, &s.k13);
    let [k6, k7, k8, k9, k10, k11, k12] = &s.k6_12;
    let k14 = sys.rhs(
        t + C14 * h,
        &(y + (k1 * A141
            + k7 * A147
            + k8 * A148
            + k9 * A149
            + k10 * A1410
            + k11 * A1411
            + k12 * A1412
            + k13 * A1413)
            * h),
    );
    let k15 = sys.rhs(
        t + C15 * h,
        &(y + (k1 * A151
            + k6 * A156
            + k7 * A157
            + k8 * A158
            + k11 * A1511
            + k12 * A1512
            + k13 * A1513
            + k14 * A1514)
            * h),
    );
    let k16 = sys.rhs(
        t + C16 * h,
        &(y + (k1 * A161
            + k6 * A166
            + k7 * A167
            + k8 * A168
            + k9 * A169
            + k13 * A1613
            + k14 * A1614
            + k15 * A1615)
            * h),
    );
    stats.rhs_evals = stats.rhs_evals.saturating_add(3);
    stats.dense_evals = stats.dense_evals.saturating_add(3);
    let ks = [k1, k6, k7, k8, k9, k10, k11, k12, k13, &k14, &k15, &k16];
    let row = |d: &[f64; 12]| -> SVector<f64, N> {
        ks.iter()
            .zip(d.iter())
            .fold(SVector::zeros(), |acc, (k, w)| acc + *k * *w)
            * h
    };
    [row(&D4), row(&D5), row(&D6), row(&D7)]
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
mod tests {
    use super::*;

    /// Row sums of `a` equal `c`; the weights `b` and the embedded `bhh`
    /// combination sum to 1, the error weights to 0.
    #[test]
    fn tableau_consistency() {
        let rows: [(&[f64], f64); 15] = [
            (&[A21], C2),
            (&[A31, A32], C3),
            (&[A41, A43], C4),
            (&[A51, A53, A54], C5),
            (&[A61, A64, A65], C6),
            (&[A71, A74, A75, A76], C7),
            (&[A81, A84, A85, A86, A87], C8),
            (&[A91, A94, A95, A96, A97, A98], C9),
            (&[A101, A104, A105, A106, A107, A108, A109], C10),
            (&[A111, A114, A115, A116, A117, A118, A119, A1110], C11),
            (
                &[A121, A124, A125, A126, A127, A128, A129, A1210, A1211],
                1.0,
            ),
            (&[A141, A147, A148, A149, A1410, A1411, A1412, A1413], C14),
            (&[A151, A156, A157, A158, A1511, A1512, A1513, A1514], C15),
            (&[A161, A166, A167, A168, A169, A1613, A1614, A1615], C16),
            (&[B1, B6, B7, B8, B9, B10, B11, B12], 1.0),
        ];
        for (i, (row, c)) in rows.iter().enumerate() {
            let s: f64 = row.iter().sum();
            assert!((s - c).abs() < 1e-13, "row {i}: {s} vs {c}");
        }
        let er: f64 = [ER1, ER6, ER7, ER8, ER9, ER10, ER11, ER12].iter().sum();
        assert!(er.abs() < 1e-13, "{er}");
        assert!((BHH1 + BHH2 + BHH3 - 1.0).abs() < 1e-15);
        // The interpolant's correction term vanishes at θ = 0 and θ = 1
        // for any constant field: Σ dⱼᵢ = 0 except for what the Hermite
        // part already carries (the rows sum to 0).
        for d in [D4, D5, D6, D7] {
            let s: f64 = d.iter().sum();
            assert!(s.abs() < 1e-11, "{s}");
        }
    }

    /// The 8th-order weights satisfy the quadrature conditions
    /// `Σ bᵢ cᵢ^(q−1) = 1/q`, `q = 1 … 8` (necessary for order 8).
    #[test]
    fn quadrature_conditions_to_order_eight() {
        let b = [B1, B6, B7, B8, B9, B10, B11, B12];
        let c = [0.0, C6, C7, C8, C9, C10, C11, 1.0];
        for q in 1..=8 {
            let s: f64 = b
                .iter()
                .zip(c.iter())
                .map(|(bi, ci)| bi * ci.powi(q - 1))
                .sum();
            assert!((s - 1.0 / f64::from(q)).abs() < 1e-13, "q = {q}: {s}");
        }
    }
}

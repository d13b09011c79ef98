/* BBC micro:bit v1 (nRF51822, Cortex-M0) as QEMU's `microbit` machine models
   it: 256 KiB flash at 0x0000_0000, 16 KiB RAM at 0x2000_0000. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   : ORIGIN = 0x20000000, LENGTH = 16K
}

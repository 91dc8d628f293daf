# The C3024 servo board link (docs/c3024-protocol.md). Read by stride-robot and stride-servo-emu.
# link: motion_code  -- stock RoboBASIC program: one byte = a stored basic motion, echoed back
#       streaming    -- custom board firmware: framed commands (sync, length, command, CRC-16)
device: /dev/ttyUSB0          # the PDA's serial port (a USB-serial adapter on a laptop)
link: [motion_code]
motion_code:
  baud: 9600                  # the board's ERX default, 8N1
  reply_timeout_ms: 100       # wait for the echo after the code left the wire
  write_timeout_ms: 200
  retries: 1                  # a lost echo is retried once; the board ignores codes while busy
  max_code: 127               # highest motion number the board program dispatches
  torque_on_code: none        # a motion that switches the servos on (MOTOR), or none
  torque_off_code: none       # a motion that runs MOTOROFF, or none
streaming:
  baud: 115200                # custom firmware; the ATmega128 at 14.7456 MHz divides 115200 exactly
  reply_timeout_ms: 20        # turnaround after request and reply crossed the wire
  write_timeout_ms: 100
  retries: 2

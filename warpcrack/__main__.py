from warpcrack.cli import main

main()
